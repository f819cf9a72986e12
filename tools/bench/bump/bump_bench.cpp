// bump_bench (tools/bump_bench.sh): the cost of bump mapping one shading point, BumpMap::apply,
// with the pattern's analytic gradient against central differences of its value (the path
// patterns without a gradient take; here forced by hiding the gradient behind an adapter).
// Patterns: the two bump maps of scenes/seed.json ("noise", scale 9, 4 octaves; "turbulence",
// scale 5, 3 octaves) and marble and wood at their defaults. Hits: 4096 points on a unit sphere
// (the seed's bumpy spheres), made up front. Counter ns_per_point; one thread.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "math/hash.h"
#include "textures/bump.h"
#include "textures/marble_pattern.h"
#include "textures/noise_pattern.h"
#include "textures/texture.h"
#include "textures/wood_pattern.h"

namespace penumbra {
namespace {

// A pattern's value without its gradient, so BumpMap differentiates numerically.
class WithoutGradient final : public Pattern {
  public:
    explicit WithoutGradient(std::unique_ptr<Pattern> pattern) : pattern_(std::move(pattern)) {}
    float value(const Vec3& p) const override { return pattern_->value(p); }

  private:
    std::unique_ptr<Pattern> pattern_;
};

struct Case {
    std::string name;
    float scale, amount;
    std::unique_ptr<Pattern> (*make)();
};

std::unique_ptr<Pattern> seedNoise() {
    NoisePatternParams p;
    p.fbm.octaves = 4;
    return std::make_unique<NoisePattern>(p);
}
std::unique_ptr<Pattern> seedTurbulence() {
    NoisePatternParams p;
    p.fbm.octaves = 3;
    p.turbulence = true;
    return std::make_unique<NoisePattern>(p);
}
std::unique_ptr<Pattern> marble() { return std::make_unique<MarblePattern>(MarbleParams()); }
std::unique_ptr<Pattern> wood() { return std::make_unique<WoodPattern>(WoodParams()); }

std::vector<SurfaceHit> sphereHits() {
    std::vector<SurfaceHit> hits(4096);
    SampleStream rng(hashWords(31, 7));
    for (SurfaceHit& hit : hits) {
        const float z = rng.next() * 2 - 1, phi = 6.2831853f * rng.next(), r = std::sqrt(1 - z * z);
        hit.ng = hit.ns = {r * std::cos(phi), r * std::sin(phi), z};
        hit.p = hit.pObject = hit.ng;
        hit.wo = hit.ng;
        hit.dpdu = {-std::sin(phi), std::cos(phi), 0};
    }
    return hits;
}

void bumpPoints(benchmark::State& state, const Case& c, bool analytic) {
    std::unique_ptr<Pattern> pattern = c.make();
    if (!analytic) pattern = std::make_unique<WithoutGradient>(std::move(pattern));
    const auto height = std::make_shared<Texture>(std::move(pattern), Transform::scale({c.scale, c.scale, c.scale}),
                                                  ColorRamp({Color(0.0f), Color(1.0f)}));
    const BumpMap bump(height, c.amount);
    const std::vector<SurfaceHit> hits = sphereHits();
    for (auto _ : state)
        for (SurfaceHit hit : hits) {
            bump.apply(hit);
            benchmark::DoNotOptimize(hit.ns);
        }
    state.counters["ns_per_point"] = benchmark::Counter(double(hits.size()) * 1e-9,
                                                        benchmark::Counter::kIsIterationInvariantRate |
                                                            benchmark::Counter::kInvert);
}

const std::vector<Case>& cases() {
    static const std::vector<Case> all = {{"seed_noise", 9, 0.03f, seedNoise},
                                          {"seed_turbulence", 5, 0.05f, seedTurbulence},
                                          {"marble", 1, 0.05f, marble},
                                          {"wood", 1, 0.05f, wood}};
    return all;
}

// Names: bump/<pattern>/<gradient|differences>.
const bool kRegistered = [] {
    for (const Case& c : cases())
        for (bool analytic : {true, false})
            benchmark::RegisterBenchmark(("bump/" + c.name + (analytic ? "/gradient" : "/differences")).c_str(),
                                         bumpPoints, c, analytic);
    return true;
}();

}  // namespace
}  // namespace penumbra

BENCHMARK_MAIN();
