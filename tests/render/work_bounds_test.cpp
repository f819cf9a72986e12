// Work and value bounds of the integrator: specular branching stays linear in max_depth once a
// path's splits are spent (and the roulette that replaces them is unbiased), and a camera sample
// whose radiance is not finite is dropped and counted, never written to the film.
#include <gtest/gtest.h>

#include <cmath>

#include "support/render_text.h"

namespace penumbra {
namespace {

// A closed box of perfect mirrors around a glass sphere, lit by a point light inside: with
// throughput_cutoff 0 no path ends before max_depth, and glass hits have two lobes. With
// `matteFloor` the floor is diffuse and the light a quad, so that the image is not black (a
// point light lights only what is diffuse); paths then end on the floor and the light.
std::string mirrorBox(int maxDepth, int splits, int spp, bool matteFloor = false) {
    const std::string wall = R"("material": "mirror"})";
    // A quad light is something paths end on: only where the image must not be black.
    const std::string light = matteFloor
                                  ? R"({"type": "quad", "corner": [-1, 2.5, -1], "edge_u": [2, 0, 0], "edge_v": [0, 0, 2], "radiance": 5})"
                                  : R"({"type": "point", "position": [0, 2, -2], "intensity": 5})";
    return R"({"film": {"width": 8, "height": 6},
      "camera": {"position": [0, 0, -2.5], "look_at": [0, 0, 0], "vfov": 60},
      "render": {"spp": )" + std::to_string(spp) + R"(, "max_depth": )" + std::to_string(maxDepth) +
           R"(, "throughput_cutoff": 0, "specular_splits": )" + std::to_string(splits) + R"(},
      "materials": {"mirror": {"type": "mirror", "color": 1.0}, "glass": {"type": "glass", "ior": 1.5}},
      "lights": [)" + light + R"(],
      "objects": [
        {"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "glass"},
        {"type": "quad", "corner": [-3, -3, -3], "edge_u": [6, 0, 0], "edge_v": [0, 6, 0], )" + wall + R"(,
        {"type": "quad", "corner": [-3, -3, 3], "edge_u": [0, 6, 0], "edge_v": [6, 0, 0], )" + wall + R"(,
        {"type": "quad", "corner": [-3, -3, -3], "edge_u": [0, 6, 0], "edge_v": [0, 0, 6], )" + wall + R"(,
        {"type": "quad", "corner": [3, -3, -3], "edge_u": [0, 0, 6], "edge_v": [0, 6, 0], )" + wall + R"(,
        {"type": "quad", "corner": [-3, -3, -3], "edge_u": [0, 0, 6], "edge_v": [6, 0, 0] )" + (matteFloor ? "}" : ", " + wall) + R"(,
        {"type": "quad", "corner": [-3, 3, -3], "edge_u": [6, 0, 0], "edge_v": [0, 0, 6], )" + wall + R"(]})";
}

uint64_t specularRays(const Rendered& r) { return r.stats.rays.reflection + r.stats.rays.refraction; }

// Without a budget the box costs 2^depth paths per camera sample; with it, at most 2^splits
// paths of max_depth bounces each: a depth of 1000 finishes, and rays grow linearly with depth.
TEST(WorkBounds, SpecularSplittingIsLinearInDepthOnceTheSplitsAreSpent) {
    const int pixels = 8 * 6, splits = 3;
    const Rendered shallow = renderText(mirrorBox(100, splits, 1));
    const Rendered deep = renderText(mirrorBox(1000, splits, 1));
    EXPECT_LE(specularRays(shallow), uint64_t(pixels) * (1u << splits) * 100);
    EXPECT_LE(specularRays(deep), uint64_t(pixels) * (1u << splits) * 1000);
    // Closed box, cutoff 0: every path runs to max_depth, so at least ten times the depth is at
    // least ten times the rays (more: deeper paths meet the glass more often, and use their splits).
    EXPECT_GE(specularRays(deep), 10 * specularRays(shallow));
}

// The roulette is unbiased: with no splits at all (a Fresnel-weighted choice at every glass hit)
// the image has the expectation of the full binary tree. Per pixel, the difference between the
// two renders has mean 0; its image mean is tested against 5 standard errors of the pixels'
// spread (false alarm ≈ 6e-7). Dropping the 1/p weight of the chosen lobe fails this by far.
TEST(WorkBounds, RouletteBetweenGlassLobesIsUnbiased) {
    const int depth = 6;
    const Rendered full = renderText(mirrorBox(depth, depth, 16, true));
    const Rendered roulette = renderText(mirrorBox(depth, 0, 16, true));
    EXPECT_LT(specularRays(roulette), specularRays(full) / 2);
    double sum = 0, sumSquares = 0;
    int n = 0;
    for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 8; ++x) {
            const double d = double(roulette.film->rgb(x, y).luminance()) - double(full.film->rgb(x, y).luminance());
            sum += d;
            sumSquares += d * d;
            ++n;
        }
    const double mean = sum / n, sd = std::sqrt(std::max(0.0, sumSquares / n - mean * mean));
    EXPECT_LE(std::abs(mean), 5 * sd / std::sqrt(double(n)) + 1e-7) << "mean difference " << mean << ", sd " << sd;
    EXPECT_GT(sd, 0);  // the roulette does change single pixels
}

// A light of radiance 3e38 seen directly: one sample is finite, the sum of two overflows a
// float. Every sample after the first is dropped and counted; the film holds 3e38, finite.
TEST(WorkBounds, NonFiniteSamplesAreDroppedAndCounted) {
    const Rendered r = renderText(R"({"film": {"width": 16, "height": 12}, "render": {"spp": 4},
      "camera": {"position": [0, 0, 0], "look_at": [0, 0, 1], "vfov": 10},
      "lights": [{"type": "quad", "corner": [-50, -50, 10], "edge_u": [0, 100, 0], "edge_v": [100, 0, 0], "radiance": 3e38}]})");
    EXPECT_EQ(r.stats.rays.nonFiniteSamples, 16u * 12u * 3u);
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 16; ++x) EXPECT_TRUE(r.film->rgb(x, y).isFinite()) << x << "," << y;
    // An ordinary scene drops nothing.
    const Rendered plain = renderText(R"({"film": {"width": 8, "height": 6}, "render": {"spp": 1},
      "lights": [{"type": "point", "position": [0, 3, 0], "intensity": 5}],
      "objects": [{"type": "quad", "corner": [-5, 0, -5], "edge_u": [0, 0, 10], "edge_v": [10, 0, 0]}]})");
    EXPECT_EQ(plain.stats.rays.nonFiniteSamples, 0u);
}

}  // namespace
}  // namespace penumbra
