// The adaptive shadow estimator is unbiased: at floor points in a penumbra, its mean over many
// independent sample keys matches the exact direct light, computed in closed form for the
// visible part of the light (light rectangle minus the occluder's projection onto the light
// plane — both axis-aligned here, so the difference is exact): Lambert's polygon formula for a
// matte floor, plus Arvo's Phong moment for a plastic one. Checked for the adaptive sampler
// and for fixed counts, at 5 standard errors (false alarm ~6e-7 per point); and so are the
// per-pixel strategies (PixelShadows.*), over simulated pixels of 16 camera samples.
#include <gtest/gtest.h>

#include <cmath>

#include "accel/accel.h"
#include "integrator/direct_lighting.h"
#include "math/hash.h"
#include "math/polygon_moments.h"
#include "support/render_text.h"

namespace penumbra {
namespace {

const char* kScene = R"({
  "materials": {"m": {"type": "matte", "color": 1}},
  "lights": [{"type": "quad", "corner": [-3.3, 4, -0.3], "edge_u": [0.6, 0, 0], "edge_v": [0, 0, 0.6], "radiance": 1}],
  "objects": [
    {"type": "quad", "corner": [-10, 0, -10], "edge_u": [0, 0, 20], "edge_v": [20, 0, 0], "material": "m"},
    {"type": "quad", "corner": [-0.9, 1, -0.3], "edge_u": [0.3, 0, 0], "edge_v": [0, 0, 0.6], "material": "m"}]})";

// The floor's material for the plastic variants: the probes look straight down, so the
// mirror direction is +y.
const char* kPlastic = R"(materials.m={"type": "plastic", "color": 0.5, "specular": 0.5, "exponent": 3})";

// The reflected radiance (L = 1) from a polygon on the light plane, for the floor material:
// albedo 1, or the plastic above.
using LobeIntegral = double (*)(const Vec3d& p, const std::vector<Vec3d>& polygon);
double matteLobe(const Vec3d& p, const std::vector<Vec3d>& polygon) {
    return polygonProjectedSolidAngle(p, {0, 1, 0}, polygon) / M_PI;
}
double plasticLobe(const Vec3d& p, const std::vector<Vec3d>& polygon) {
    return 0.5 * matteLobe(p, polygon) + 0.5 * (3 + 2) / (2 * M_PI) * polygonPhongMoment(p, {0, 1, 0}, {0, 1, 0}, 3, polygon);
}

// Exact reflected radiance at floor point p from the visible part of the light.
double exactRadiance(const Vec3d& p, LobeIntegral lobe) {
    const double lx0 = -3.3, lx1 = -2.7, lz0 = -0.3, lz1 = 0.3, h = 4, ho = 1;
    // Project the occluder's rectangle from p onto the light plane y = h.
    const double k = h / ho;  // p + k·(o − p) lies on y = h for o on y = ho (p.y = 0)
    const double ox0 = p.x + k * (-0.9 - p.x), ox1 = p.x + k * (-0.6 - p.x);
    const double oz0 = p.z + k * (-0.3 - p.z), oz1 = p.z + k * (0.3 - p.z);
    const double ix0 = std::max(lx0, std::min(ox0, ox1)), ix1 = std::min(lx1, std::max(ox0, ox1));
    const double iz0 = std::max(lz0, std::min(oz0, oz1)), iz1 = std::min(lz1, std::max(oz0, oz1));
    auto rectangle = [&](double x0, double x1, double z0, double z1) {
        return lobe(p, {{x0, h, z0}, {x1, h, z0}, {x1, h, z1}, {x0, h, z1}});
    };
    double visible = rectangle(lx0, lx1, lz0, lz1);
    if (ix0 < ix1 && iz0 < iz1) visible -= rectangle(ix0, ix1, iz0, iz1);
    return visible;
}

struct Moments {
    double mean, standardError, exact;
};

// The direct light at `hit` through its material's Bsdf.
DirectLightingResult directLight(const LoadedScene& s, const Accel& accel, const SurfaceHit& hit,
                                 const ShadowSampling& sampling, uint64_t key, ShadowScratch& scratch) {
    Bsdf bsdf;
    s.scene.materials[hit.material]->bsdf(hit, bsdf);
    return estimateDirectLighting(s.scene, accel, hit, bsdf, sampling, LightSampleKeys{key, 0, uint32_t(sampling.maxSamples / 2)},
                                  scratch);
}

// Mean and standard error of n independent estimates at floor point (x, 0, 0.05).
Moments estimateAt(const LoadedScene& s, const Accel& accel, const ShadowSampling& sampling, double x, int n,
                   LobeIntegral lobe = matteLobe) {
    Ray probe;
    probe.o = {float(x), 0.5f, 0.05f};
    probe.d = {0, -1, 0};
    HitRecord record;
    EXPECT_TRUE(accel.intersect(probe, record));
    const SurfaceHit hit = accel.surfaceHit(probe, record);
    ShadowScratch scratch;
    double sum = 0, sum2 = 0;
    for (int k = 0; k < n; ++k) {
        const double v = directLight(s, accel, hit, sampling, hashWords(uint64_t(k), 77), scratch).radiance.g;
        sum += v;
        sum2 += v * v;
    }
    const double mean = sum / n, var = std::max(0.0, sum2 / n - mean * mean);
    return {mean, std::sqrt(var / n), exactRadiance(Vec3d(hit.p), lobe)};
}

// Points across the penumbra (x from near the umbra to near the lit edge) and one lit.
const double kProbes[] = {-0.28, -0.2, -0.12, 0.15, 0.25, 0.5};

void expectUnbiased(int minSamples, int maxSamples, const std::string& sampling = "area", bool plastic = false) {
    std::vector<std::string> overrides = {"render.light_sampling=\"" + sampling + "\""};
    if (plastic) overrides.push_back(kPlastic);
    LoadedScene s = loadSceneFromText(kScene, "adaptive.json", ".", overrides);
    const Accel accel(s.scene.geometries);
    ShadowSampling shadow;
    shadow.minSamples = minSamples;
    shadow.maxSamples = maxSamples;
    for (double x : kProbes) {
        const Moments m = estimateAt(s, accel, shadow, x, 20000, plastic ? plasticLobe : matteLobe);
        EXPECT_LE(std::abs(m.mean - m.exact), 5 * m.standardError + 1e-4 * m.exact)
            << "x = " << x << ": mean " << m.mean << " exact " << m.exact << " standard error " << m.standardError;
    }
}

TEST(AdaptiveShadows, AdaptiveEstimatorIsUnbiased) { expectUnbiased(4, 64); }
TEST(AdaptiveShadows, FixedEstimatorIsUnbiased) { expectUnbiased(16, 16); }
TEST(AdaptiveShadows, SolidAngleSamplingIsUnbiased) { expectUnbiased(4, 64, "solid_angle"); }
TEST(AdaptiveShadows, PlasticIsUnbiased) { expectUnbiased(4, 64, "area", true); }

// The ratio estimator at a lit probe equals the closed form (to meanTolerance, relative) with
// no spread over sample keys, and in the umbra is exactly 0.
void expectNoiseFreeWhereLitOrInUmbra(const std::vector<std::string>& overrides, LobeIntegral lobe,
                                      double meanTolerance) {
    LoadedScene s = loadSceneFromText(kScene, "adaptive.json", ".", overrides);
    const Accel accel(s.scene.geometries);
    ShadowSampling shadow;
    shadow.ratioEstimator = true;
    const Moments lit = estimateAt(s, accel, shadow, 0.9, 200, lobe);
    EXPECT_NEAR(lit.mean, lit.exact, meanTolerance * lit.exact);
    EXPECT_LT(lit.standardError, 1e-6 * lit.exact);
    const Moments umbra = estimateAt(s, accel, shadow, 0.0, 200, lobe);
    EXPECT_EQ(umbra.mean, 0.0);
    EXPECT_EQ(umbra.standardError, 0.0);
}

TEST(RatioEstimator, NoiseFreeWhereLitOrInUmbra) { expectNoiseFreeWhereLitOrInUmbra({}, matteLobe, 1e-6); }

TEST(RatioEstimator, GlossyLobeNoiseFreeWhereLitOrInUmbra) {
    // A plastic floor: the Phong lobe's share comes from Arvo's moment, so a lit point is
    // exact too, not just its diffuse part. The probe looks straight down: r = +y.
    expectNoiseFreeWhereLitOrInUmbra({kPlastic}, plasticLobe, 1e-5);
}

TEST(RatioEstimator, NarrowLobeMissedBySamplesTakesTheDiffuseVisibility) {
    // A 20 × 20 light 1 above a floor of Phong exponent 1000: the lobe (about 0.03 rad wide)
    // covers a ten-thousandth of the light, so 8 area samples practically never weigh it and
    // its own visibility ratio is undefined; the estimator then takes the diffuse lobe's
    // (1 here, fully lit) and returns the closed form exactly, where plain Monte Carlo is
    // almost always 0 and rarely enormous.
    const char* scene = R"({
      "materials": {"m": {"type": "plastic", "color": 0.5, "specular": 0.5, "exponent": 1000}},
      "lights": [{"type": "quad", "corner": [-10, 1, -10], "edge_u": [20, 0, 0], "edge_v": [0, 0, 20], "radiance": 1}],
      "objects": [{"type": "quad", "corner": [-10, 0, -10], "edge_u": [0, 0, 20], "edge_v": [20, 0, 0], "material": "m"}]})";
    LoadedScene s = loadSceneFromText(scene, "narrow.json", ".");
    const Accel accel(s.scene.geometries);
    ShadowSampling shadow;
    shadow.ratioEstimator = true;
    shadow.minSamples = shadow.maxSamples = 8;
    Ray probe;
    probe.o = {0.3f, 0.5f, 0.2f};
    probe.d = {0, -1, 0};
    HitRecord record;
    ASSERT_TRUE(accel.intersect(probe, record));
    const SurfaceHit hit = accel.surfaceHit(probe, record);
    const Vec3d p(hit.p), up(0, 1, 0);
    const std::vector<Vec3d> light = {{-10, 1, -10}, {10, 1, -10}, {10, 1, 10}, {-10, 1, 10}};
    const double exact = 0.5 / M_PI * polygonProjectedSolidAngle(p, up, light) +
                         0.5 * (1000 + 2) / (2 * M_PI) * polygonPhongMoment(p, up, up, 1000, light);
    ASSERT_GT(0.5 * (1000 + 2) / (2 * M_PI) * polygonPhongMoment(p, up, up, 1000, light), 0.4);  // the lobe is most of it
    ShadowScratch scratch;
    for (int k = 0; k < 50; ++k) {
        const double v = directLight(s, accel, hit, shadow, hashWords(uint64_t(k), 3), scratch).radiance.g;
        EXPECT_NEAR(v, exact, 1e-5 * exact) << "key " << k;
    }
}

TEST(RatioEstimator, ConsistentBiasShrinksWithSamples) {
    // A ratio of two estimates from the same samples is biased at finite counts but converges:
    // with 64 samples per point its mean is within 1% of the exact value at every probe (the
    // measured bias), and never farther than with 4 — for the diffuse lobe and the glossy one.
    for (bool plastic : {false, true}) {
        LoadedScene s = loadSceneFromText(kScene, "adaptive.json", ".", plastic ? std::vector<std::string>{kPlastic}
                                                                                 : std::vector<std::string>{});
        const Accel accel(s.scene.geometries);
        const LobeIntegral lobe = plastic ? plasticLobe : matteLobe;
        for (double x : kProbes) {
            ShadowSampling few, many;
            few.ratioEstimator = many.ratioEstimator = true;
            few.minSamples = few.maxSamples = 4;
            many.minSamples = many.maxSamples = 64;
            const Moments a = estimateAt(s, accel, few, x, 20000, lobe), b = estimateAt(s, accel, many, x, 20000, lobe);
            const double biasFew = std::abs(a.mean - a.exact), biasMany = std::abs(b.mean - b.exact);
            EXPECT_LT(biasMany, 0.01 * b.exact + 5 * b.standardError) << "x = " << x;
            EXPECT_LE(biasMany, biasFew + 5 * (a.standardError + b.standardError)) << "x = " << x;
            testing::Test::RecordProperty(std::string(plastic ? "plastic" : "matte") + "_bias_at_" + std::to_string(x),
                                          std::to_string(biasMany / b.exact));
        }
    }
}

TEST(AdaptiveShadows, SpendsRaysOnlyInThePenumbra) {
    LoadedScene s = loadSceneFromText(kScene, "adaptive.json", ".");
    const Accel accel(s.scene.geometries);
    ShadowSampling sampling;
    sampling.minSamples = 4;
    sampling.maxSamples = 64;
    auto raysAt = [&](float x) {
        Ray probe;
        probe.o = {x, 0.5f, 0.05f};
        probe.d = {0, -1, 0};
        HitRecord record;
        EXPECT_TRUE(accel.intersect(probe, record));
        const SurfaceHit hit = accel.surfaceHit(probe, record);
        ShadowScratch scratch;
        double rays = 0;
        for (int k = 0; k < 1000; ++k)
            rays += directLight(s, accel, hit, sampling, hashWords(k, 5), scratch).shadowRays;
        return rays / 1000;
    };
    EXPECT_EQ(raysAt(0.9f), 4.0);   // fully lit: the pilot agrees, never extended
    EXPECT_EQ(raysAt(0.0f), 4.0);   // umbra: likewise
    EXPECT_GT(raysAt(0.2f), 30.0);  // penumbra: mostly extended to the maximum
}

// A simulated pixel: camera sample s shades the floor at (xs[s], 0, 0.05) and takes its light
// samples as the renderer would (integrator/renderer.cpp): its own stream, or block s of the
// pixel's when `sampling.pixelStratified`; with visibility reuse, through the pixel's history.
struct PixelProbe {
    const LoadedScene& scene;
    const Accel& accel;
    std::vector<SurfaceHit> hits;
    std::vector<double> exact;  // per sample, the exact light at its point

    PixelProbe(const LoadedScene& s, const Accel& a, const std::vector<double>& xs) : scene(s), accel(a) {
        for (double x : xs) {
            Ray probe;
            probe.o = {float(x), 0.5f, 0.05f};
            probe.d = {0, -1, 0};
            HitRecord record;
            EXPECT_TRUE(accel.intersect(probe, record));
            hits.push_back(accel.surfaceHit(probe, record));
            exact.push_back(exactRadiance(Vec3d(hits.back().p), matteLobe));
        }
    }
    // The pixel's value (green) and its shadow rays.
    std::pair<double, int> render(const ShadowSampling& sampling, uint64_t pixelKey, ShadowScratch& scratch) const {
        std::vector<LightHistory> history(scene.scene.lights.size());
        double sum = 0;
        int rays = 0;
        for (size_t s = 0; s < hits.size(); ++s) {
            const uint32_t perStream = uint32_t(sampling.maxSamples / 2);
            const LightSampleKeys keys =
                sampling.sharesPixelStratification()
                    ? LightSampleKeys{pixelKey, uint32_t(s) * perStream, uint32_t(hits.size()) * perStream}
                    : LightSampleKeys{hashWords(pixelKey, s), 0, perStream};
            Bsdf bsdf;
            scene.scene.materials[hits[s].material]->bsdf(hits[s], bsdf);
            const DirectLightingResult r =
                estimateDirectLighting(scene.scene, accel, hits[s], bsdf, sampling, keys, scratch, nullptr,
                                       sampling.reuseProbability < 1 ? history.data() : nullptr);
            sum += r.radiance.g;
            rays += r.shadowRays;
        }
        return {sum / double(hits.size()), rays};
    }
    // Over n pixels: the mean value, its standard error, the exact mean and the mean rays per pixel.
    Moments moments(const ShadowSampling& sampling, int n, double* raysPerPixel = nullptr) const {
        ShadowScratch scratch;
        double sum = 0, sum2 = 0, rays = 0;
        for (int k = 0; k < n; ++k) {
            const auto [v, r] = render(sampling, hashWords(uint64_t(k), 91), scratch);
            sum += v;
            sum2 += v * v;
            rays += r;
        }
        if (raysPerPixel) *raysPerPixel = rays / n;
        double exactMean = 0;
        for (double e : exact) exactMean += e / double(exact.size());
        const double mean = sum / n;
        return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n), exactMean};
    }
};

// 16 camera samples across [from, to) in order (the renderer's strata are in scanline order, so
// a pixel's first samples lie on one side of it).
std::vector<double> footprint(double from, double to) {
    std::vector<double> xs;
    for (int s = 0; s < 16; ++s) xs.push_back(from + (to - from) * (s + 0.5) / 16);
    return xs;
}

ShadowSampling pixelSampling(int minSamples, int maxSamples, float reuse) {
    ShadowSampling sampling;
    sampling.minSamples = minSamples;
    sampling.maxSamples = maxSamples;
    sampling.pixelStratified = true;
    sampling.reuseProbability = reuse;
    return sampling;
}

ShadowSampling perSample(int samples, float reuse, int reuseAfter) {
    ShadowSampling sampling = pixelSampling(samples, samples, reuse);
    sampling.pixelStratified = false;
    sampling.reuseAfter = reuseAfter;
    return sampling;
}

// Footprints across each edge of a penumbra in both directions (the lit edge is at x = 0.3, the
// umbra's at 0.1), and inside it: where reuse's history is wrong for the later samples.
const std::pair<double, double> kFootprints[] = {{0.36, 0.26}, {0.26, 0.36}, {0.04, 0.14}, {0.14, 0.04}, {0.15, 0.25}};

// Both per-pixel strategies (shared stratification, visibility reuse) are unbiased: the mean of
// 3000 pixels is within 5 standard errors (false alarm ~6e-7 each) of the exact mean over the
// pixel's points, for fixed and adaptive counts, reuse with and without shared stratification.
TEST(PixelShadows, PixelStrategiesAreUnbiased) {
    LoadedScene s = loadSceneFromText(kScene, "adaptive.json", ".");
    const Accel accel(s.scene.geometries);
    for (const auto& [from, to] : kFootprints) {
        const PixelProbe pixel(s, accel, footprint(from, to));
        for (const ShadowSampling& sampling :
             {pixelSampling(8, 8, 1), pixelSampling(4, 32, 1), pixelSampling(8, 8, 0.25f), perSample(2, 0.1f, 1)}) {
            const Moments m = pixel.moments(sampling, 3000);
            EXPECT_LE(std::abs(m.mean - m.exact), 5 * m.standardError + 1e-5 * m.exact)
                << "footprint " << from << " → " << to << ", rays " << sampling.minSamples << "…"
                << sampling.maxSamples << ", reuse " << sampling.reuseProbability << ": mean " << m.mean << " exact "
                << m.exact << " standard error " << m.standardError;
        }
    }
}

// Var(b)/Var(a) of the value of 4000 simulated pixels whose 16 samples all shade the floor at x,
// recorded as the test's variance_ratio.
double pixelVarianceRatio(double x, const ShadowSampling& a, const ShadowSampling& b) {
    LoadedScene s = loadSceneFromText(kScene, "adaptive.json", ".");
    const Accel accel(s.scene.geometries);
    const PixelProbe pixel(s, accel, std::vector<double>(16, x));
    const Moments ma = pixel.moments(a, 4000), mb = pixel.moments(b, 4000);
    const double ratio = (mb.standardError * mb.standardError) / (ma.standardError * ma.standardError);
    testing::Test::RecordProperty("variance_ratio", std::to_string(ratio));
    return ratio;
}

// Sharing one stratification of the light over a pixel's 16 samples × 8 rays lowers the
// variance of a penumbra pixel against 16 stratifications of their own: each stream's 64 points
// are one (0, 6, 2)-net instead of 16 independent 4-point nets. Here the occluder's edge crosses
// the light parallel to its side, a step in one coordinate, which a net of n points resolves to
// 1/n of the light (variance ∝ n⁻²): 16 nets of 4 against one of 64 is 1/16, measured 0.060.
// With 4000 pixels each the variances' ratio has a relative standard error of about 3 %, so the
// bound of 0.25 is far from both the measurement and no gain (1).
TEST(PixelShadows, SharedStratificationLowersPenumbraVariance) {
    EXPECT_LT(pixelVarianceRatio(0.17, perSample(8, 1, 2), pixelSampling(8, 8, 1)), 0.25);
}

// The adaptive rule keeps samples stratified on their own even when the pixel stratification is
// asked for (ShadowSampling::sharesPixelStratification): at the lit side of the penumbra (x =
// 0.26) sharing the pixel's net gave 13.8× the variance of per-sample streams (3.4× with the
// pilots and the extra rays from separate sequences), where a fixed count gains 17× (0.059). So
// both settings must give the same variance here; with 4000 pixels each the ratio's relative
// standard error is about 3 %, and 1.5 is far from 1 and from 3.4.
TEST(PixelShadows, AdaptiveCountsStratifyPerSample) {
    ShadowSampling own = pixelSampling(4, 32, 1);
    own.pixelStratified = false;
    EXPECT_LT(pixelVarianceRatio(0.26, own, pixelSampling(4, 32, 1)), 1.5);
}

// Reuse traces rays only where the pixel's history does not settle it: a lit pixel with reuse
// 1/4 after 2 agreeing samples traces 2·8 + 14·8/4 = 44 rays in expectation, against 128; the
// mean of 2000 pixels is within 5 standard errors of a binomial count's (σ = 8·√(14·¼·¾)/√2000).
TEST(PixelShadows, ReuseSkipsRaysWhereThePixelAgrees) {
    LoadedScene s = loadSceneFromText(kScene, "adaptive.json", ".");
    const Accel accel(s.scene.geometries);
    for (const auto& [from, to] : {std::pair{0.5, 0.6}, std::pair{-0.05, 0.05}}) {
        const PixelProbe pixel(s, accel, footprint(from, to));
        double rays = 0;
        pixel.moments(pixelSampling(8, 8, 0.25f), 2000, &rays);
        EXPECT_NEAR(rays, 44.0, 5 * 8 * std::sqrt(14 * 0.25 * 0.75 / 2000)) << from << " → " << to;
    }
    // Across an edge the history sees the penumbra and stops skipping: nearly every ray is traced.
    const PixelProbe edge(s, accel, footprint(0.15, 0.25));
    double rays = 0;
    edge.moments(pixelSampling(8, 8, 0.25f), 2000, &rays);
    EXPECT_GT(rays, 120.0);
}

}  // namespace
}  // namespace penumbra
