// render.target_error through the renderer (integrator/target_error.h), on two small scenes
// against a reference rendered here (512 spp, another seed; its own relMSE adds to the error
// measured against it: a few % of the target on soft shadows, more on glass and mirror).
// - The true relMSE of a target render is at most 1.35 × the target: the estimate it stops on is
//   unbiased, its spread over 48×36 pixels × 3 channels is ~5 %, and the rounds stop at the
//   first estimate at or below the target. And it is not wasteful: at least target/4, unless
//   the pilot alone (4 spp) was already below the target.
// - The estimate of the halves against the true error: within a factor 1.35 either way on soft
//   shadows; on the glass and mirror scene it runs low (0.38–0.62× measured, part of that the
//   reference's own error), bound 4.
// - The image is unbiased: the pixels' differences from the reference have mean 0 (|t| < 5;
//   independent pixels, normal by the central limit theorem; false alarm ~6e-7).
// - Same image bit for bit at 1 and 2 threads.
// - Its Sobol′ camera samples do no worse than the jittered grid at 64 spp (1.2× allowed).
// - Bad values and what it cannot be combined with are scene errors at the key.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "support/render_text.h"

namespace penumbra {
namespace {

// Soft shadows of analytic shapes on a floor before a wall, under one quad light.
const char* kShadows = R"({
  "film": {"width": 48, "height": 36},
  "camera": {"position": [0, 2.5, -5], "look_at": [0, 0.6, 0], "vfov": 40},
  "materials": {"floor": {"type": "matte", "color": 0.7}, "ball": {"type": "matte", "color": [0.8, 0.3, 0.2]},
                "cone": {"type": "plastic", "color": 0.4}},
  "lights": [{"type": "quad", "corner": [-1, 3.5, -1], "edge_u": [2, 0, 0], "edge_v": [0, 0, 1], "radiance": 6}],
  "objects": [
    {"type": "quad", "corner": [-10, 0, -10], "edge_u": [0, 0, 20], "edge_v": [20, 0, 0], "material": "floor"},
    {"type": "quad", "corner": [-10, 0, 3], "edge_u": [20, 0, 0], "edge_v": [0, 10, 0], "material": "floor"},
    {"type": "sphere", "center": [-0.8, 0.6, 0], "radius": 0.6, "material": "ball"},
    {"type": "cone", "base": [0.9, 0, 0.3], "top": [0.9, 1.4, 0.3], "base_radius": 0.5, "top_radius": 0,
     "material": "cone"}]})";

// A mirror and a glass sphere too: hits through specular bounces.
const char* kSpecular = R"({
  "film": {"width": 48, "height": 36},
  "camera": {"position": [0, 3, -4], "look_at": [0, 0.5, 0], "vfov": 45},
  "materials": {"floor": {"type": "matte", "color": 0.7}, "ball": {"type": "matte", "color": 0.5},
                "mirror": {"type": "mirror", "color": 0.9}, "glass": {"type": "glass", "ior": 1.5}},
  "lights": [{"type": "quad", "corner": [-1, 4, -1], "edge_u": [2, 0, 0], "edge_v": [0, 0, 2], "radiance": 5}],
  "objects": [
    {"type": "quad", "corner": [-10, 0, -10], "edge_u": [0, 0, 20], "edge_v": [20, 0, 0], "material": "floor"},
    {"type": "sphere", "center": [0, 0.6, 0], "radius": 0.6, "material": "ball"},
    {"type": "sphere", "center": [1.4, 0.5, 0.6], "radius": 0.5, "material": "mirror"},
    {"type": "sphere", "center": [-1.4, 0.5, 0.4], "radius": 0.5, "material": "glass"}]})";

Rendered reference(const char* scene) {
    return renderText(scene, {"render.spp=512", "render.seed=1"});
}

// tools/convergence.py's relMSE of x against r, and the t of their pixels' luminance differences.
struct Comparison {
    double relMse = 0, t = 0;
};

Comparison compare(const Film& x, const Film& r) {
    double sum = 0, sumD = 0, sumD2 = 0;
    const int w = x.fullWidth(), h = x.fullHeight(), n = w * h;
    for (int py = 0; py < h; ++py)
        for (int px = 0; px < w; ++px) {
            const Color a = x.rgb(px, py), b = r.rgb(px, py);
            for (int c = 0; c < 3; ++c) sum += double(a[c] - b[c]) * (a[c] - b[c]) / (double(b[c]) * b[c] + 0.01);
            const double d = double(a.luminance()) - b.luminance();
            sumD += d;
            sumD2 += d * d;
        }
    const double mean = sumD / n, sd = std::sqrt(std::max(0.0, sumD2 / n - mean * mean) * n / (n - 1));
    return {sum / (3.0 * n), mean / (sd / std::sqrt(double(n)))};
}

// `estimateFactor`: how far the estimate may be from the true relMSE, either way.
void expectReaches(const char* scene, const Rendered& ref, double target, double estimateFactor) {
    const Rendered r = renderText(scene, {"render.target_error=" + std::to_string(target)});
    ASSERT_FALSE(r.stats.rounds.empty());
    const Comparison c = compare(*r.film, *ref.film);
    const double estimate = r.stats.rounds.back().estimatedRelMse;
    const int spp = r.stats.samplesPerPixel;
    const std::string what = "target " + std::to_string(target) + ": spp " + std::to_string(spp) + " in " +
                             std::to_string(r.stats.rounds.size()) + " rounds, estimate " + std::to_string(estimate) +
                             ", true relMSE " + std::to_string(c.relMse);
    EXPECT_LE(estimate, target) << what;
    EXPECT_LE(c.relMse, 1.35 * target) << what;
    if (r.stats.rounds.size() > 1) {
        EXPECT_GE(c.relMse, target / 4) << what;
    }
    EXPECT_LT(estimate, estimateFactor * c.relMse) << what;
    EXPECT_GT(estimate, c.relMse / estimateFactor) << what;
    EXPECT_LT(std::abs(c.t), 5.0) << what;
    EXPECT_EQ(r.stats.meanSamplesPerPixel, double(spp));
}

TEST(TargetError, ReachesTheTargetOnSoftShadows) {
    const Rendered ref = reference(kShadows);
    for (double target : {1e-2, 1e-3}) expectReaches(kShadows, ref, target, 1.35);
}

TEST(TargetError, ReachesTheTargetThroughSpecularBounces) {
    const Rendered ref = reference(kSpecular);
    // The estimate runs low here (0.38–0.62× the true relMSE measured; with a 256-spp reference
    // 0.30×, so part of it is the reference's own error): pixels that see the light in the mirror
    // are heavy-tailed, and the metric's denominator, the pixel's own mean, grows with their spread.
    for (double target : {1e-2, 1e-3}) expectReaches(kSpecular, ref, target, 4.0);
}

// The target mode's Owen-scrambled Sobol′ camera samples against the jittered grid at 64 spp:
// the camera index is shuffled per pixel, so its points do not follow the light points', whose
// indices s·M/2 … are related to it; unshuffled, the correlation left 2.4–2.7× the grid's
// relMSE at 64 spp (tools/reports/target_error.md), shuffled 0.7–0.8× on analytic_wall and cones.
TEST(TargetError, SobolCameraSamplesDoNoWorseThanTheGrid) {
    const Rendered ref = reference(kShadows);
    const auto relMse = [&](const char* sampling) {
        return compare(*renderText(kShadows, {"render.spp=64", std::string("render.camera_sampling=\"") + sampling + "\""}).film,
                       *ref.film)
            .relMse;
    };
    const double sobol = relMse("sobol"), grid = relMse("stratified");
    EXPECT_LE(sobol, 1.2 * grid) << "sobol " << sobol << ", grid " << grid;
}

TEST(TargetError, SameImageAtAnyThreadCount) {
    const Rendered one = renderText(kShadows, {"render.target_error=3e-4"}, 1),
                   two = renderText(kShadows, {"render.target_error=3e-4"}, 2);
    ASSERT_EQ(one.stats.samplesPerPixel, two.stats.samplesPerPixel);
    EXPECT_GT(one.stats.rounds.size(), 1u);
    for (int y = 0; y < one.film->fullHeight(); ++y)
        for (int x = 0; x < one.film->fullWidth(); ++x) ASSERT_EQ(one.film->rgb(x, y), two.film->rgb(x, y)) << x << "," << y;
}

TEST(TargetError, StopsAtTheMostSamples) {
    const Rendered r = renderText(kShadows, {"render.target_error=1e-6", "render.max_spp=9"});
    EXPECT_EQ(r.stats.samplesPerPixel, 8);
    EXPECT_GT(r.stats.rounds.back().estimatedRelMse, 1e-6);
}

std::string loadError(const std::vector<std::string>& overrides) {
    try {
        loadSceneFromText(kShadows, "test.json", PENUMBRA_SOURCE_DIR "/scenes", overrides);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "no error";
}

TEST(TargetError, BadValuesAndCombinationsAreSceneErrors) {
    auto expectError = [](const std::vector<std::string>& overrides, const std::string& part) {
        const std::string what = loadError(overrides);
        EXPECT_NE(what.find(part), std::string::npos) << what;
        EXPECT_EQ(what.rfind("test.json", 0), 0u) << what;
    };
    for (const char* bad : {"0", "-1e-3", "1.5", "\"small\"", "nan", "1e999"})
        expectError({std::string("render.target_error=") + bad}, "/render/target_error");
    expectError({"render.target_error=1e-3", "render.adaptive={}"}, "cannot be combined with render.adaptive");
    expectError({"render.target_error=1e-3", "render.spp_split=[0,2]"}, "cannot be combined with render.spp_split");
    expectError({"render.target_error=1e-3", "render.camera_sampling=\"stratified\""}, "/render/camera_sampling");
    expectError({"render.target_error=1e-3", "output.aovs=[\"shadow\"]"}, "compositing AOV");
    expectError({"render.target_error=1e-3", "render.shadow_samples.reuse=0.5"}, "cannot be combined with render.shadow");
    expectError({"render.max_spp=64"}, "max_spp applies only with render.target_error");
    expectError({"render.target_error=1e-3", "render.max_spp=1"}, "/render/max_spp");
    // The sampling it renders with.
    const LoadedScene fine = loadSceneFromText(kShadows, "t.json", ".", {"render.target_error=1e-4"});
    EXPECT_EQ(fine.render.shadow.maxSamples, 8);
    EXPECT_EQ(fine.render.cameraSampling, CameraSampling::Sobol);
    EXPECT_EQ(fine.render.spp, 4096);
}

}  // namespace
}  // namespace penumbra
