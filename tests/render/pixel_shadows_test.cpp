// The per-pixel shadow strategies through the whole renderer (render.shadow_samples:
// stratification "pixel", reuse, specular): each renders, pixel by pixel, an unbiased estimate
// of the same image as every camera sample on its own stratification of the light (the default
// before per-pixel stratification). Test: per pixel the difference d = new − old of two
// renders with the same seed has mean 0 (both are unbiased for the pixel's integral), and the
// pixels' differences are independent (every number is keyed by its pixel), so
// t = mean(d)/(sd(d)/√n) over n pixels is within ±5 (normal by the central limit theorem; false
// alarm ~6e-7). This checks the renderer's wiring (keys, index blocks, which hits count as after
// a bounce) and catches gross errors; it is not sensitive to small biases (dropping reuse's
// 1/probability weight passes here): that is what the estimator-level tests are for.
// The estimator-level tests, against exact values, are PixelShadows.* in adaptive_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "support/render_text.h"

namespace penumbra {
namespace {

// A matte floor, a matte sphere casting a soft shadow, a mirror sphere showing floor and shadow
// (hits reached through a specular bounce), a glass sphere, under one quad light.
const char* kScene = R"({
  "film": {"width": 48, "height": 48},
  "camera": {"position": [0, 3, -4], "look_at": [0, 0.5, 0], "vfov": 45},
  "render": {"spp": 16},
  "materials": {"floor": {"type": "matte", "color": 0.7}, "ball": {"type": "matte", "color": 0.5},
                "mirror": {"type": "mirror", "color": 0.9}, "glass": {"type": "glass", "ior": 1.5}},
  "lights": [{"type": "quad", "corner": [-1, 4, -1], "edge_u": [2, 0, 0], "edge_v": [0, 0, 2], "radiance": 5}],
  "objects": [
    {"type": "quad", "corner": [-10, 0, -10], "edge_u": [0, 0, 20], "edge_v": [20, 0, 0], "material": "floor"},
    {"type": "sphere", "center": [0, 0.6, 0], "radius": 0.6, "material": "ball"},
    {"type": "sphere", "center": [1.4, 0.5, 0.6], "radius": 0.5, "material": "mirror"},
    {"type": "sphere", "center": [-1.4, 0.5, 0.4], "radius": 0.5, "material": "glass"}]})";

// Every camera sample with its own stratification of the light (the default is per pixel).
const char* kSample = R"(render.shadow_samples.stratification="sample")";

// t of the pixels' differences between renders with overrides `b` and with `a`.
double pairedT(const std::vector<std::string>& b, const std::vector<std::string>& a = {kSample}) {
    const Rendered ra = renderText(kScene, a), rb = renderText(kScene, b);
    double sum = 0, sum2 = 0;
    const int w = ra.film->fullWidth(), h = ra.film->fullHeight(), n = w * h;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double d = double(rb.film->rgb(x, y).luminance()) - ra.film->rgb(x, y).luminance();
            sum += d;
            sum2 += d * d;
        }
    const double mean = sum / n, sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean) * n / (n - 1));
    EXPECT_GT(sd, 0.0) << "the two renders are identical: the settings changed nothing";
    return mean / (sd / std::sqrt(double(n)));
}

TEST(PixelShadows, SharedStratificationRendersTheSameImage) { EXPECT_LT(std::abs(pairedT({})), 5.0); }

TEST(PixelShadows, ReuseRendersTheSameImage) {
    EXPECT_LT(std::abs(pairedT({"render.shadow_samples.reuse=0.25"})), 5.0);
    EXPECT_LT(std::abs(pairedT({kSample, "render.shadow_samples.reuse=0.1", "render.shadow_samples.reuse_after=1"})),
              5.0);
}

TEST(PixelShadows, FewerSpecularShadowRaysRenderTheSameImage) {
    EXPECT_LT(std::abs(pairedT({kSample, "render.shadow_samples.specular=2"})), 5.0);
    EXPECT_LT(std::abs(pairedT({"render.shadow_samples.specular=2", "render.shadow_samples.min=4",
                                "render.shadow_samples.max=16"})),
              5.0);
}

TEST(PixelShadows, SpecularCountAppliesAfterABounceOnly) {
    // Rays per camera sample: the camera's hits keep 8, the mirror's and glass's hits take 2.
    const Rendered a = renderText(kScene), b = renderText(kScene, {"render.shadow_samples.specular=2"});
    EXPECT_EQ(a.stats.rays.reflection, b.stats.rays.reflection);
    EXPECT_LT(b.stats.rays.shadow, a.stats.rays.shadow);
    const Rendered direct = renderText(kScene, {"render.max_depth=0"}),
                   directFew = renderText(kScene, {"render.max_depth=0", "render.shadow_samples.specular=2"});
    EXPECT_EQ(direct.stats.rays.shadow, directFew.stats.rays.shadow);
}

}  // namespace
}  // namespace penumbra
