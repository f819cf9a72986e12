// Specular transport through the whole renderer: a glass slab's transmittance converges to
// (1−R)/(1+R) as max_depth grows; a mirror shows a quad light exactly where the law of
// reflection puts it; glass of index 1 is invisible; absorption follows Beer–Lambert; and a
// scene without glass or mirrors traces no reflection or refraction rays.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/render_text.h"

namespace penumbra {
namespace {

// Camera at the origin looking down +z at a big light (radiance 1) behind a glass slab
// between z = 2 and z = 3 whose outward normals face -z (front) and +z (back).
std::string slabScene(const std::string& glass) {
    return R"({
      "film": {"width": 8, "height": 8},
      "camera": {"position": [0, 0, 0], "look_at": [0, 0, 1], "vfov": 2},
      "render": {"spp": 1},
      "materials": {"glass": )" + glass + R"(},
      "lights": [{"type": "quad", "corner": [-50, -50, 10], "edge_u": [0, 100, 0], "edge_v": [100, 0, 0], "radiance": 1}],
      "objects": [
        {"type": "quad", "corner": [-20, -20, 2], "edge_u": [0, 40, 0], "edge_v": [40, 0, 0], "material": "glass"},
        {"type": "quad", "corner": [-20, -20, 3], "edge_u": [40, 0, 0], "edge_v": [0, 40, 0], "material": "glass"}]})";
}

double centreValue(const Rendered& r) {
    double sum = 0;
    for (int y = 3; y < 5; ++y)
        for (int x = 3; x < 5; ++x) sum += r.film->rgb(x, y).g;
    return sum / 4;
}

TEST(Specular, SlabTransmittanceConvergesToOneMinusROverOnePlusR) {
    const double R = 0.04;  // normal incidence, n = 1.5
    const std::string scene = slabScene(R"({"type": "glass", "ior": 1.5})");
    // Depth 2: straight through, (1−R)². Depth 4: plus one internal round trip, (1−R)²(1+R²).
    EXPECT_NEAR(centreValue(renderText(scene, {"render.max_depth=2"})), (1 - R) * (1 - R), 2e-6);
    EXPECT_NEAR(centreValue(renderText(scene, {"render.max_depth=4"})), (1 - R) * (1 - R) * (1 + R * R), 2e-6);
    // Deep: the series Σ (1−R)²R^2k = (1−R)/(1+R) = 0.923077, cut where a path's weight < 1e-6.
    EXPECT_NEAR(centreValue(renderText(scene, {"render.max_depth=64", "render.throughput_cutoff=1e-9"})),
                (1 - R) / (1 + R), 2e-6);
    EXPECT_EQ(centreValue(renderText(scene, {"render.max_depth=1"})), 0.0);  // cannot get out
}

TEST(Specular, AbsorptionIsBeerLambert) {
    // One unit of glass that transmits 0.5 per unit at density 1, density 2: factor 0.25.
    const std::string scene = slabScene(R"({"type": "glass", "ior": 1.5, "absorption": 0.5, "density": 2})");
    const double R = 0.04;
    // Tolerance: the two spawn offsets (the rounding of the quads' hit points, parallelogram.h)
    // shorten the 1-unit inside path by ~1e-6 at most, which changes 0.5^(2·d) by ~1e-6 relative.
    EXPECT_NEAR(centreValue(renderText(scene, {"render.max_depth=2"})), (1 - R) * (1 - R) * 0.25, 1e-5 * 0.25);
}

TEST(Specular, IndexOneGlassIsInvisible) {
    const std::string plain = R"({
      "film": {"width": 24, "height": 16}, "camera": {"position": [0, 1, -4], "look_at": [0, 0.5, 0], "vfov": 45},
      "render": {"spp": 4, "shadow_samples": {"min": 8, "max": 8}, "max_depth": 4},
      "materials": {"floor": {"type": "matte", "color": 0.6}, "clear": {"type": "glass", "ior": 1}},
      "lights": [{"type": "quad", "corner": [-1, 3, -1], "edge_u": [2, 0, 0], "edge_v": [0, 0, 2], "radiance": 4}],
      "objects": [{"type": "quad", "corner": [-5, 0, -5], "edge_u": [0, 0, 10], "edge_v": [10, 0, 0], "material": "floor"})";
    const Rendered without = renderText(plain + "]}");
    const Rendered with = renderText(plain + R"(, {"type": "sphere", "center": [0, 0.5, 0], "radius": 0.4, "material": "clear"}]})",
                                     {"render.max_depth=4"});
    // Same camera rays continue straight through; only the shadow differs (glass blocks
    // shadow rays), so compare pixels the sphere's shadow cannot reach: the upper half.
    int compared = 0;
    for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 24; ++x) {
            EXPECT_NEAR(with.film->rgb(x, y).g, without.film->rgb(x, y).g, 1e-4 + 1e-3 * without.film->rgb(x, y).g)
                << x << "," << y;
            ++compared;
        }
    EXPECT_GT(with.stats.rays.refraction, 0u);
    EXPECT_EQ(compared, 144);
}

TEST(Specular, MirrorShowsTheLightWhereReflectionPutsIt) {
    // Mirror in the plane z = 5 facing the camera at the origin; the light at z = 0 (behind the
    // camera... to its side: x in [1, 2], y in [-0.5, 0.5]) faces +z. A camera ray d hits the
    // mirror at 5d/d.z, reflects to (d.x, d.y, -d.z) and reaches z = 0 at 10·(d.x, d.y)/d.z.
    const std::string scene = R"({
      "film": {"width": 64, "height": 32}, "camera": {"position": [0, 0, 0], "look_at": [0, 0, 1], "vfov": 20},
      "render": {"spp": 4},
      "materials": {"mirror": {"type": "mirror", "color": 0.8}},
      "lights": [{"type": "quad", "corner": [1, -0.5, 0], "edge_u": [1, 0, 0], "edge_v": [0, 1, 0], "radiance": 2}],
      "objects": [{"type": "quad", "corner": [-10, -10, 5], "edge_u": [0, 20, 0], "edge_v": [20, 0, 0], "material": "mirror"}]})";
    const Rendered r = renderText(scene);
    const PerspectiveCamera camera(r.scene.camera, 64, 32);
    auto onLight = [&](float px, float py) {
        const Vec3 d = camera.generateRay(px, py).d;
        const float x = 10 * d.x / d.z, y = 10 * d.y / d.z;
        return x > 1 && x < 2 && y > -0.5f && y < 0.5f;
    };
    int lit = 0, dark = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x) {
            const bool a = onLight(x, y), b = onLight(x + 1, y), c = onLight(x, y + 1), d = onLight(x + 1, y + 1);
            const float v = r.film->rgb(x, y).g;
            if (a && b && c && d) {
                EXPECT_NEAR(v, 0.8f * 2, 1e-5) << x << "," << y;  // reflectance × radiance
                ++lit;
            } else if (!a && !b && !c && !d) {
                EXPECT_EQ(v, 0.0f) << x << "," << y;
                ++dark;
            }
        }
    EXPECT_GT(lit, 50);
    EXPECT_GT(dark, 500);
    EXPECT_EQ(r.stats.rays.refraction, 0u);
}

TEST(Specular, GlassSphereCentreTransmitsLikeASlab) {
    // Seen through its centre, a glass sphere is a slab at normal incidence: every internal
    // reflection retraces the diameter, so the centre pixel converges to L·(1−R)/(1+R). The
    // pixel spans 0.002° around the axis, where R differs from R(0°) by < 1e-9.
    const std::string scene = R"({
      "film": {"width": 2, "height": 2}, "camera": {"position": [0, 0, -5], "look_at": [0, 0, 0], "vfov": 0.004},
      "render": {"spp": 4, "max_depth": 32, "throughput_cutoff": 1e-9},
      "materials": {"glass": {"type": "glass", "ior": 1.5}},
      "lights": [{"type": "quad", "corner": [-50, -50, 10], "edge_u": [0, 100, 0], "edge_v": [100, 0, 0], "radiance": 3}],
      "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "glass"}]})";
    const Rendered r = renderText(scene);
    const double R = 0.04;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) EXPECT_NEAR(r.film->rgb(x, y).g, 3 * (1 - R) / (1 + R), 3e-5) << x << "," << y;
}

TEST(Specular, MirrorShowsTheTexturedFloorAsTheMirroredCameraSeesIt) {
    // Half a checkered floor (x < 0) lit by a point light, a mirror in the plane x = 0. Camera A
    // at x = -1.5 looks down at the mirror; camera B, A mirrored to x = +1.5, looks at the floor
    // with the mirror removed. Where A's ray meets the mirror before the floor, A's pixel (x, y) sees
    // what B's pixel (W−1−x, y) sees, times the mirror's 0.9 — up to antialiasing noise on
    // checker edges, since the two renders jitter their samples independently.
    const std::string common = R"(
      "render": {"spp": 256},
      "materials": {"floor": {"type": "matte", "color": {"texture": "checker", "scale": 0.5, "colors": [0.8, 0.2]}},
                    "mirror": {"type": "mirror", "color": 0.9}},
      "lights": [{"type": "point", "position": [-2, 3, 0.5], "intensity": 6}],
      "objects": [{"type": "quad", "corner": [-5, 0, -5], "edge_u": [0, 0, 10], "edge_v": [5, 0, 0], "material": "floor"})";
    const std::string a = R"({"film": {"width": 48, "height": 32},
      "camera": {"position": [-1.5, 2, 0], "look_at": [0.5, 0, 0], "vfov": 40},)" + common +
        R"(, {"type": "quad", "corner": [0, -1, -6], "edge_u": [0, 0, 12], "edge_v": [0, 7, 0], "material": "mirror"}]})";
    const std::string b = R"({"film": {"width": 48, "height": 32},
      "camera": {"position": [1.5, 2, 0], "look_at": [-0.5, 0, 0], "vfov": 40},)" + common + "]}";
    const Rendered ra = renderText(a), rb = renderText(b);
    const PerspectiveCamera camera(ra.scene.camera, 48, 32);
    int compared = 0, off = 0;
    double sumRelative = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 48; ++x) {
            bool mirrorFirst = true;  // at all four pixel corners
            for (int c = 0; c < 4; ++c) {
                const Vec3 d = camera.generateRay(float(x + (c & 1)), float(y + (c >> 1))).d;
                mirrorFirst = mirrorFirst && d.x > 0 && (d.y >= 0 || 1.5f / d.x < 2 / -d.y);
            }
            const float va = ra.film->rgb(x, y).g, vb = 0.9f * rb.film->rgb(47 - x, y).g;
            if (!mirrorFirst || vb <= 0) continue;
            ++compared;
            const double relative = std::abs(va - vb) / vb;
            sumRelative += relative;
            off += relative > 0.02;
        }
    ASSERT_GT(compared, 300);
    EXPECT_LT(sumRelative / compared, 0.005);
    EXPECT_LT(double(off) / compared, 0.05);  // only pixels on checker edges may differ
}

TEST(Specular, BumpAmountZeroIsBitIdenticalToNoBump) {
    std::ifstream in(PENUMBRA_SOURCE_DIR "/scenes/seed.json");
    std::stringstream text;
    text << in.rdbuf();
    const std::vector<std::string> small = {"film.width=64", "film.height=48", "render.spp=1"};
    std::vector<std::string> zero = small;
    zero.push_back(R"(materials.bumpy_red.bump={"texture": "noise", "scale": 9, "amount": 0})");
    const Rendered a = renderText(text.str(), zero);
    nlohmann::json scene = nlohmann::json::parse(text.str(), nullptr, true, true);
    scene["materials"]["bumpy_red"].erase("bump");
    const Rendered c = renderText(scene.dump(), small);
    ASSERT_EQ(a.film->rgbBuffer().size(), c.film->rgbBuffer().size());
    EXPECT_EQ(std::memcmp(a.film->rgbBuffer().data(), c.film->rgbBuffer().data(), a.film->rgbBuffer().size() * sizeof(Color)), 0);
}

TEST(Specular, DiffuseSceneTracesNoSpecularRays) {
    const Rendered r = renderText(R"({"film": {"width": 16, "height": 16},
      "lights": [{"type": "point", "position": [0, 3, 0], "intensity": 1}],
      "objects": [{"type": "quad", "corner": [-5, 0, -5], "edge_u": [0, 0, 10], "edge_v": [10, 0, 0]}]})");
    EXPECT_EQ(r.stats.rays.reflection, 0u);
    EXPECT_EQ(r.stats.rays.refraction, 0u);
}

}  // namespace
}  // namespace penumbra
