// Robustness far from the origin: scenes/cones.json (analytic shapes and a quad light) moved as
// a whole. An offset that is exact in float (every coordinate stays representable) must give
// the same image up to the rounding of absolute hit points; 1e5 away on an oblique axis, where
// one float ulp is 0.008 scene units, the image must still be clean — no acne (dark speckles
// on lit surfaces), no holes at the rims — and agree with the original away from silhouettes,
// which move by the rounding of the shapes' own coordinates.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/render_text.h"

namespace penumbra {
namespace {

using nlohmann::json;

// Adds `offset` to every point of the scene (camera, lights, objects); directions and edges
// stay as they are.
std::string translated(const std::string& text, const Vec3d& offset) {
    json scene = json::parse(text, nullptr, true, true);
    auto shift = [&](json& p) {
        for (int i = 0; i < 3; ++i) p[size_t(i)] = p[size_t(i)].get<double>() + offset[size_t(i)];
    };
    shift(scene["camera"]["position"]);
    shift(scene["camera"]["look_at"]);
    for (json& light : scene["lights"]) shift(light.contains("corner") ? light["corner"] : light["position"]);
    for (json& object : scene["objects"])
        for (const char* key : {"corner", "base", "top", "center"})
            if (object.contains(key)) shift(object[key]);
    return scene.dump();
}

std::string conesScene() {
    std::ifstream in(PENUMBRA_SOURCE_DIR "/scenes/cones.json");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

const std::vector<std::string> kSmall = {"film.width=160", "film.height=120", "render.spp=4",
                                         "render.shadow_samples.min=16", "render.shadow_samples.max=16"};

// A speckle: a pixel much darker than in the reference while its 3×3 neighbourhood in the
// reference is uniform (so it is not a silhouette or shadow edge that merely moved) and its own
// neighbours in the test image are not dark (an isolated defect, as acne is; a feature that
// moved darkens its neighbours too). Widespread darkening is caught by the mean difference.
int countSpeckles(const Film& reference, const Film& test) {
    int speckles = 0;
    for (int y = 1; y < 119; ++y)
        for (int x = 1; x < 159; ++x) {
            const float r = reference.rgb(x, y).g;
            float lo = r, hi = r;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    lo = std::min(lo, reference.rgb(x + dx, y + dy).g);
                    hi = std::max(hi, reference.rgb(x + dx, y + dy).g);
                }
            const bool uniform = hi - lo < 0.1f * hi;
            int darkNeighbours = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    darkNeighbours += (dx || dy) && test.rgb(x + dx, y + dy).g < 0.8f * r;
            if (uniform && r > 0.02f && test.rgb(x, y).g < 0.5f * r && darkNeighbours <= 1) {
                ++speckles;
                ADD_FAILURE() << "speckle at " << x << "," << y << ": " << test.rgb(x, y).g << " where the reference has " << r;
            }
        }
    return speckles;
}

TEST(Translation, ExactOffsetGivesTheSameImage) {
    // 1024 on each axis: the scene's coordinates have at most 4 significant decimals below 10,
    // so they stay representable within ulp(1024) = 1.2e-4 … not all exactly; the difference
    // is the rounding of absolute hit points, ~1e-4 of a unit.
    const std::string base = conesScene();
    const Rendered a = renderText(base, kSmall);
    const Rendered b = renderText(translated(base, {1024, 1024, 1024}), kSmall);
    int differing = 0;
    double sum = 0;
    for (int y = 0; y < 120; ++y)
        for (int x = 0; x < 160; ++x) {
            const float va = a.film->rgb(x, y).g, vb = b.film->rgb(x, y).g;
            sum += std::abs(va - vb);
            differing += std::abs(va - vb) > 0.02f * std::max(va, 0.05f);
        }
    EXPECT_LT(differing, 160 * 120 / 100);  // under 1% of pixels beyond 2% (shadow-edge samples)
    EXPECT_LT(sum / (160 * 120), 2e-3);
    EXPECT_EQ(countSpeckles(*a.film, *b.film), 0);
}

TEST(Translation, FarObliqueOffsetStaysClean) {
    const std::string base = conesScene();
    const Rendered a = renderText(base, kSmall);
    const double far = 1e5 / std::sqrt(3.0);
    const Rendered b = renderText(translated(base, {far, far, -far}), kSmall);
    EXPECT_EQ(countSpeckles(*a.film, *b.film), 0);
    EXPECT_EQ(countSpeckles(*b.film, *a.film), 0);  // and no bright holes (light leaking through rims)
    double sum = 0, total = 0;
    for (int y = 0; y < 120; ++y)
        for (int x = 0; x < 160; ++x) {
            sum += std::abs(a.film->rgb(x, y).g - b.film->rgb(x, y).g);
            total += a.film->rgb(x, y).g;
        }
    EXPECT_LT(sum / total, 0.05);  // silhouettes shift by < 0.004 units, a third of a pixel
}

}  // namespace
}  // namespace penumbra
