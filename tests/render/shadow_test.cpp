// Shadow geometry (tests/render/support/shadow_setup.h): umbra pixels must be exactly black,
// lit pixels must carry the unoccluded value, penumbra pixels something strictly in between.
#include <gtest/gtest.h>

#include <cmath>

#include "math/polygon_moments.h"
#include "support/render_text.h"
#include "support/shadow_setup.h"

namespace penumbra {
namespace {

using namespace shadow_setup;

const double kAlbedo = 0.5;

// Camera below the occluder (it must not see it) looking straight down at the floor.
std::string scene(const std::string& light, const std::string& extra) {
    return R"({
      "film": {"width": 64, "height": 64},
      "camera": {"position": [0, 0.9, 0], "look_at": [0, 0, 0], "up": [0, 0, 1], "vfov": 90},
      "render": {"spp": 4)" + extra + R"(},
      "materials": {"m": {"type": "matte", "color": 0.5}},
      "lights": [)" + light + R"(],
      "objects": [
        {"type": "quad", "corner": [-10, 0, -10], "edge_u": [0, 0, 20], "edge_v": [20, 0, 0], "material": "m"},
        {"type": "quad", "corner": [-0.9, 1, -0.3], "edge_u": [0.3, 0, 0], "edge_v": [0, 0, 0.6], "material": "m"}]})";
}

TEST(Shadow, PointLightHardShadowIsTheProjectedSquare) {
    const Vec3d light(-3, kH, 0);
    const Rendered r = renderText(scene(R"({"type": "point", "position": [-3, 4, 0], "intensity": 10})", ""));
    const PerspectiveCamera camera(r.scene.camera, kSize, kSize);
    const Rect shadow{kS * kOccluder.x0 - (kS - 1) * light.x, kS * kOccluder.x1 - (kS - 1) * light.x,
                      kS * kOccluder.z0 - (kS - 1) * light.z, kS * kOccluder.z1 - (kS - 1) * light.z};
    int inside = 0, outside = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const Rect f = footprint(camera, x, y);
            const double v = r.film->rgb(x, y).g;
            const Vec3d c = floorPoint(camera, x + 0.5, y + 0.5), d = light - c;
            const double lit = kAlbedo / M_PI * 10 * (d.y / std::sqrt(dot(d, d))) / dot(d, d);
            if (shadow.contains(f)) {
                EXPECT_EQ(v, 0.0) << x << "," << y;
                ++inside;
            } else if (shadow.disjoint(f)) {
                // Only camera jitter varies within a pixel: 2% covers E's change across it.
                EXPECT_NEAR(v, lit, 0.02 * lit) << x << "," << y;
                ++outside;
            } else {
                EXPECT_GT(v, 0.0) << x << "," << y;
                EXPECT_LT(v, lit * 1.02) << x << "," << y;
            }
        }
    EXPECT_GT(inside, 100);
    EXPECT_GT(outside, 1000);
}

// `strictPenumbra`: with a fixed, large sample count every penumbra pixel is strictly
// between black and lit. The adaptive sampler may legitimately return 0 or slightly more
// than lit for a penumbra pixel whose pilot samples all agree (it is unbiased, not
// noise-free; tests/render/adaptive_test.cpp checks its mean), so there only the range
// [0, 1.05·lit] is required.
void expectSoftShadow(const std::string& samplingKeys, bool strictPenumbra) {
    const Rendered r = renderText(scene(
        R"({"type": "quad", "corner": [-3.3, 4, -0.3], "edge_u": [0.6, 0, 0], "edge_v": [0, 0, 0.6], "radiance": 100})",
        samplingKeys));
    const PerspectiveCamera camera(r.scene.camera, kSize, kSize);
    const auto [whole, umbra] = quadShadow(kQuadLight);
    const std::vector<Vec3d>& quad = kQuadLightCorners;
    int umbraPixels = 0, litPixels = 0, penumbraPixels = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const Rect f = footprint(camera, x, y);
            const double v = r.film->rgb(x, y).g;
            const double lit = kAlbedo / M_PI * 100 * polygonProjectedSolidAngle(floorPoint(camera, x + 0.5, y + 0.5), {0, 1, 0}, quad);
            if (umbra.contains(f)) {
                EXPECT_EQ(v, 0.0) << "umbra pixel " << x << "," << y;
                ++umbraPixels;
            } else if (whole.disjoint(f)) {
                // Unoccluded: the 4×(≥4) stratified area samples of a light this small and far
                // have a spread of a few percent; 5% is far below the lit/penumbra contrast.
                EXPECT_NEAR(v, lit, 0.05 * lit) << "lit pixel " << x << "," << y;
                ++litPixels;
            } else if (whole.contains(f) && umbra.disjoint(f)) {
                if (strictPenumbra) {
                    EXPECT_GT(v, 0.0) << "penumbra pixel " << x << "," << y;
                    EXPECT_LT(v, lit) << "penumbra pixel " << x << "," << y;
                } else {
                    EXPECT_GE(v, 0.0) << "penumbra pixel " << x << "," << y;
                    EXPECT_LT(v, 1.05 * lit) << "penumbra pixel " << x << "," << y;
                }
                ++penumbraPixels;
            }
        }
    EXPECT_GT(umbraPixels, 30);
    EXPECT_GT(litPixels, 1000);
    EXPECT_GT(penumbraPixels, 100);
}

TEST(Shadow, QuadLightUmbraAndPenumbraWithFixedSamples) {
    expectSoftShadow(R"(, "shadow_samples": {"min": 64, "max": 64})", true);
}

TEST(Shadow, QuadLightUmbraAndPenumbraWithAdaptiveSamples) {
    expectSoftShadow(R"(, "shadow_samples": {"min": 4, "max": 64, "tolerance": 0.05})", false);
}

}  // namespace
}  // namespace penumbra
