// Memory per primitive: what a 10⁵-primitive scene of every analytic kind costs in its own
// records and in Embree's BVH (Embree's memory monitor), against the figure issue 10 set — 150
// bytes a primitive all in for compact storage; and that meshes share their vertex buffer with
// Embree rather than copying it (the difference between a shared and a copied mesh is exactly
// the copy).
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "accel/accel.h"
#include "geometry/triangle_mesh.h"
#include "scene/loader.h"

namespace penumbra {
namespace {

// n analytic primitives, a quarter of each kind, scattered over a square of side 2√n.
std::string scatteredShapes(int n) {
    std::mt19937 rng(3);
    const float side = 2 * std::sqrt(float(n));
    std::uniform_real_distribution<float> at(-side / 2, side / 2), size(0.2f, 0.6f);
    std::ostringstream s;
    s << R"({"objects": [)";
    for (int i = 0; i < n; ++i) {
        const float x = at(rng), z = at(rng), r = size(rng);
        s << (i ? "," : "");
        switch (i % 4) {
            case 0: s << R"({"type":"cone","base":[)" << x << ",0," << z << R"(],"top":[)" << x << "," << 4 * r << "," << z
                      << R"(],"base_radius":)" << r << R"(,"top_radius":0})"; break;
            case 1: s << R"({"type":"cylinder","base":[)" << x << ",0," << z << R"(],"top":[)" << x << "," << 3 * r << "," << z
                      << R"(],"radius":)" << r / 3 << "}"; break;
            case 2: s << R"({"type":"sphere","center":[)" << x << "," << r << "," << z << R"(],"radius":)" << r << "}"; break;
            default: s << R"({"type":"disk","center":[)" << x << ",0.01," << z << R"(],"normal":[0,1,0],"radius":)" << r << "}";
        }
    }
    s << "]}";
    return s.str();
}

struct Bytes {
    double records = 0, embree = 0;
};

Bytes perPrimitive(const std::string& text, const std::string& storage) {
    const LoadedScene s = loadSceneFromText(text, "memory.json", ".", {"render.shape_storage=\"" + storage + "\""});
    size_t records = 0, primitives = 0;
    for (const auto& g : s.scene.geometries) {
        records += g->recordBytes();
        primitives += g->primitiveCount();
    }
    const Accel accel(s.scene.geometries);
    return {double(records) / double(primitives), double(accel.embreeBytes()) / double(primitives)};
}

TEST(Memory, PerPrimitiveBoundOnA1e5Scene) {
    const std::string text = scatteredShapes(100000);
    const Bytes compact = perPrimitive(text, "compact");
    const Bytes expanded = perPrimitive(text, "expanded");
    std::printf("[ metric ] bytes per primitive: compact records %.1f + Embree %.1f; expanded records %.1f + Embree %.1f\n",
                compact.records, compact.embree, expanded.records, expanded.embree);
    // The records: a quarter each of 36 (cone), 32 (cylinder), 16 (sphere) and 28 (disk) bytes,
    // plus 4 for the material, plus each kind's one run of objects (12 bytes; the kinds
    // alternate regularly: geometry/object_runs.h) — exactly.
    EXPECT_DOUBLE_EQ(compact.records, (36 + 32 + 16 + 28) / 4.0 + 4 + 4 * 12 / 1e5);
    EXPECT_LE(compact.records + compact.embree, 150);
    // The expanded solver form is bigger and the BVH the same.
    EXPECT_GT(expanded.records, 2 * compact.records);
    EXPECT_NEAR(expanded.embree, compact.embree, 0.05 * compact.embree);
}

TEST(Memory, MeshVerticesAreSharedWithEmbreeNotCopied) {
    GeometryList shared, copied;
    const int cells = 200;  // 80 000 triangles, 40 401 vertices
    for (GeometryList* list : {&shared, &copied}) {
        auto mesh = std::make_unique<TriangleMesh>();
        for (int j = 0; j <= cells; ++j)
            for (int i = 0; i <= cells; ++i) mesh->positions.owned().push_back({float(i), 0.01f * float((i * j) % 7), float(j)});
        for (int j = 0; j < cells; ++j)
            for (int i = 0; i < cells; ++i) {
                const uint32_t a = uint32_t(j * (cells + 1) + i);
                for (uint32_t v : {a, a + cells + 1, a + 1, a + 1, a + cells + 1, a + cells + 2}) mesh->indices.push_back(v);
            }
        if (list == &shared)
            mesh->prepare(ShapeStorage::Auto);  // pads the vertices, so Embree may read them in place
        else
            mesh->positions.owned().shrink_to_fit();  // no padding: Embree must copy
        list->push_back(std::move(mesh));
    }
    const size_t vertexBytes = size_t(cells + 1) * (cells + 1) * sizeof(Vec3);
    const size_t withShared = Accel(shared).embreeBytes(), withCopy = Accel(copied).embreeBytes();
    ASSERT_GT(withCopy, withShared);
    EXPECT_GE(withCopy - withShared, vertexBytes);
    EXPECT_LE(withCopy - withShared, vertexBytes + 4096);  // the copy and its allocation's rounding
}

}  // namespace
}  // namespace penumbra
