// HARD_CASES.md case 25: the same rays through Embree's single-ray and packet entry points
// give identical answers, for every geometry kind the renderer uses (triangles, quads and the
// analytic user geometry of scenes/cones.json), in every packet width Accel picks (1, 4, 8, 16),
// also when the batch's rays are spawned at a primitive.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "accel/accel.h"
#include "math/hash.h"
#include "support/render_text.h"

namespace penumbra {
namespace {

TEST(Packets, OccludedAgreesWithSingleRays) {
    for (const char* file : {"/scenes/cones.json", "/scenes/default.json", "/scenes/seed.json"}) {
        std::ifstream in(std::string(PENUMBRA_SOURCE_DIR) + file);
        std::stringstream text;
        text << in.rdbuf();
        const LoadedScene s = loadSceneFromText(text.str(), file, PENUMBRA_SOURCE_DIR "/scenes");
        const Accel accel(s.scene.geometries);
        SampleStream rng(hashWords(25, 1));
        int disagreements = 0, blockedCount = 0, total = 0;
        for (int batch = 0; batch < 600; ++batch) {
            ShadowRays rays;
            rays.count = 1 + batch % ShadowRays::kMax;  // every width and remainder
            for (int i = 0; i < rays.count; ++i) {
                const Vec3 o(rng.next() * 8 - 4, rng.next() * 3, rng.next() * 8 - 4);
                rays.o.set(i, o);
                rays.d.set(i, Vec3(rng.next() * 8 - 4, rng.next() * 3, rng.next() * 8 - 4) - o);
            }
            uint8_t blocked[ShadowRays::kMax];
            accel.occluded(rays, blocked);
            for (int i = 0; i < rays.count; ++i) {
                const bool single = accel.occluded(rays[i]);
                disagreements += single != bool(blocked[i]);
                blockedCount += single;
                ++total;
            }
        }
        EXPECT_EQ(disagreements, 0) << file;
        EXPECT_GT(blockedCount, total / 20) << file;  // the rays do meet geometry
        EXPECT_LT(blockedCount, total) << file;
    }
}

void expectEachLaneSkipsItsPrimitive(const std::string& sceneText) {
    const LoadedScene s = loadSceneFromText(sceneText, "floor.json", ".");
    const Accel accel(s.scene.geometries);
    HitRecord floor;
    Ray down;
    down.o = {0.5f, 1, 0.5f};
    down.d = {0, -1, 0};
    ASSERT_TRUE(accel.intersect(down, floor));
    SampleStream rng(hashWords(25, 2));
    int wrong = 0;
    for (int batch = 0; batch < 200; ++batch) {
        ShadowRays rays;
        rays.count = 1 + batch % ShadowRays::kMax;
        const bool leaves = batch % 3 != 0;
        if (leaves) rays.leaving = {floor.geomID, floor.primID, floor.instID};
        for (int i = 0; i < rays.count; ++i) {
            rays.o.set(i, {rng.next() * 8 - 4, -1e-3f, rng.next() * 8 - 4});
            rays.d.set(i, {0, 1, 0});
        }
        uint8_t blocked[ShadowRays::kMax];
        accel.occluded(rays, blocked);
        for (int i = 0; i < rays.count; ++i) {
            wrong += bool(blocked[i]) == leaves;
            wrong += accel.occluded(rays[i]) == leaves;
            HitRecord hit;
            wrong += accel.intersect(rays[i], hit) == leaves;
        }
    }
    EXPECT_EQ(wrong, 0) << sceneText;
}

// Rays spawned at a surface carry the primitive they leave (a batch of shadow rays: one for all
// of them), and every lane skips it. Rays from just below a floor quad straight up through it,
// claiming to leave it or nothing, in every width: those that leave it pass, the others are
// blocked by it, in packets as singly; the floor placed directly and as a prototype's, by an
// instance (whose rays into object space keep the context that names it).
TEST(Packets, EachLaneSkipsThePrimitiveItLeaves) {
    const std::string floorQuad = R"({"type": "quad", "corner": [-5, 0, -5], "edge_u": [0, 0, 10], "edge_v": [10, 0, 0]})";
    for (const std::string& scene :
         {R"({"objects": [)" + floorQuad + "]}",
          R"({"prototypes": {"floor": {"objects": [)" + floorQuad +
              R"(]}}, "objects": [{"type": "instance", "prototype": "floor", "matrix": [1, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, -0.25]}]})"})
        expectEachLaneSkipsItsPrimitive(scene);
}

}  // namespace
}  // namespace penumbra
