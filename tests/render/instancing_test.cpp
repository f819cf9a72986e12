// Instancing (geometry/instance_set.h): a prototype placed by an identity instance renders bit
// for bit as its objects placed directly — every kind (quads, cones, cylinders, spheres, disks, a
// mesh), textured and bump-mapped, mirror and glass, every AOV; instance objects and an
// instance_set of the same matrices are bit-identical; a rigidly placed instance matches the same
// objects placed there directly up to the rounding of their coordinates; far from the origin an
// instanced scene renders as at the origin (no acne from the trip into object space).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "math/transform.h"
#include "support/render_text.h"

namespace penumbra {
namespace {

using nlohmann::json;

json seedScene() {
    std::ifstream in(PENUMBRA_SOURCE_DIR "/scenes/seed.json");
    std::stringstream s;
    s << in.rdbuf();
    json scene = json::parse(s.str(), nullptr, true, true);
    // The kinds seed.json lacks: a disk and a textured mesh.
    scene["objects"].push_back({{"type", "disk"}, {"center", {2.6, 0.9, 0.2}}, {"normal", {-1, 0.2, -0.4}}, {"radius", 0.5},
                                {"material", "marble"}});
    scene["objects"].push_back({{"type", "mesh"},
                                {"file", "meshes/torus.obj"},
                                {"material", "bumpy_red"},
                                {"transform", {{"scale", 0.5}, {"translate", {-1.6, 1.6, -0.2}}}}});
    return scene;
}

const std::vector<std::string> kSmall = {"film.width=96", "film.height=72", "render.spp=2",
                                         "output.aovs=[\"depth\",\"normal\",\"albedo\",\"samples\"]"};

// The scene with its objects moved into prototype "all", placed by `placements`.
json instanced(json scene, const json& placements) {
    scene["prototypes"] = {{"all", {{"objects", scene["objects"]}}}};
    scene["objects"] = placements;
    return scene;
}

template <typename T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expectBitIdentical(const Rendered& a, const Rendered& b) {
    EXPECT_TRUE(sameBytes(a.film->rgbBuffer(), b.film->rgbBuffer()));
    EXPECT_TRUE(sameBytes(a.film->alphaBuffer(), b.film->alphaBuffer()));
    EXPECT_TRUE(sameBytes(a.film->depthBuffer(), b.film->depthBuffer()));
    EXPECT_TRUE(sameBytes(a.film->normalBuffer(), b.film->normalBuffer()));
    EXPECT_TRUE(sameBytes(a.film->albedoBuffer(), b.film->albedoBuffer()));
    EXPECT_TRUE(sameBytes(a.film->samplesBuffer(), b.film->samplesBuffer()));
    EXPECT_EQ(a.stats.rays.total(), b.stats.rays.total());
}

// A float32 .npy file (format version 1) of `rows` × 12, written as numpy.save would.
std::string writeMatrices(const std::string& name, const std::vector<std::array<float, 12>>& rows) {
    const std::string path = (std::filesystem::temp_directory_path() / ("penumbra_instancing_" + name + ".npy")).string();
    std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::to_string(rows.size()) + ", 12), }";
    while ((10 + header.size() + 1) % 64 != 0) header += ' ';
    header += '\n';
    std::ofstream out(path, std::ios::binary);
    const uint16_t length = uint16_t(header.size());
    out.write("\x93NUMPY\x01\x00", 8);
    out.write(reinterpret_cast<const char*>(&length), 2);
    out << header;
    for (const auto& r : rows) out.write(reinterpret_cast<const char*>(r.data()), sizeof r);
    return path;
}

constexpr std::array<float, 12> kIdentityRows = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};

TEST(Instancing, IdentityInstanceIsBitIdenticalForEveryKind) {
    const json scene = seedScene();
    const Rendered direct = renderText(scene.dump(), kSmall, 2);
    const Rendered viaObject = renderText(instanced(scene, {{{"type", "instance"}, {"prototype", "all"}}}).dump(), kSmall, 2);
    expectBitIdentical(direct, viaObject);
    const std::string file = writeMatrices("identity", {kIdentityRows});
    const Rendered viaSet =
        renderText(instanced(scene, {{{"type", "instance_set"}, {"prototype", "all"}, {"matrix", file}}}).dump(), kSmall, 2);
    expectBitIdentical(direct, viaSet);
    std::filesystem::remove(file);
}

TEST(Instancing, OnePrototypePerObjectIsBitIdenticalToo) {
    json scene = seedScene();
    const Rendered direct = renderText(scene.dump(), kSmall, 2);
    json placements = json::array();
    for (size_t i = 0; i < scene["objects"].size(); ++i) {
        const std::string name = "p" + std::to_string(i);
        scene["prototypes"][name] = {{"objects", {scene["objects"][i]}}};
        placements.push_back({{"type", "instance"}, {"prototype", name}, {"matrix", kIdentityRows}});
    }
    scene["objects"] = placements;
    expectBitIdentical(direct, renderText(scene.dump(), kSmall, 2));
}

// Two rigid placements, as instance objects and as the rows of an instance_set.
TEST(Instancing, InstanceSetEqualsInstanceObjects) {
    const json scene = seedScene();
    const Transform a = Transform::translate({0.4f, 0, 0.3f}) * Transform::rotate(20, {0, 1, 0});
    const Transform b = Transform::translate({-3, 0.1f, 4}) * Transform::rotate(-35, {0, 1, 0.1f}) * Transform::scale({0.5f, 0.5f, 0.5f});
    std::vector<std::array<float, 12>> rows;
    json objects = json::array();
    for (const Transform* t : {&a, &b}) {
        std::array<float, 12> r;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 4; ++j) r[4 * i + j] = t->matrix().m[i][j];
        rows.push_back(r);
        objects.push_back({{"type", "instance"}, {"prototype", "all"}, {"matrix", r}});
    }
    const std::string file = writeMatrices("two", rows);
    const Rendered viaObjects = renderText(instanced(scene, objects).dump(), kSmall, 2);
    const Rendered viaSet =
        renderText(instanced(scene, {{{"type", "instance_set"}, {"prototype", "all"}, {"matrix", file}}}).dump(), kSmall, 2);
    expectBitIdentical(viaObjects, viaSet);
    std::filesystem::remove(file);
}

// Pixel statistics of two renders of the same picture whose geometry differs by rounding only.
struct Agreement {
    double meanRelativeDifference = 0;  // |Σa − Σb| / Σa over the green channel
    double differingFraction = 0;       // pixels differing by more than 5% of the brighter
};

Agreement agreement(const Film& a, const Film& b) {
    double sumA = 0, sumB = 0;
    int differing = 0, count = 0;
    for (int y = 0; y < a.fullHeight(); ++y)
        for (int x = 0; x < a.fullWidth(); ++x) {
            const double ga = a.rgb(x, y).g, gb = b.rgb(x, y).g;
            sumA += ga;
            sumB += gb;
            ++count;
            if (std::abs(ga - gb) > 0.05 * std::max(ga, gb) + 1e-4) ++differing;
        }
    return {std::abs(sumA - sumB) / sumA, double(differing) / count};
}

// A mesh (textured, bump-mapped) and analytic shapes placed by a rotation and a translation,
// against the same objects given at their placed positions. Textures of the analytic shapes
// live in frames built from their own axes, so those are untextured here; the mesh's object
// space is its file's in both cases.
TEST(Instancing, RigidPlacementMatchesTheObjectsPlacedDirectly) {
    json scene = seedScene();
    const Transform t = Transform::translate({0.3f, 0.05f, -0.2f}) * Transform::rotate(25, {0, 1, 0});
    const json prototypeObjects = {
        {{"type", "mesh"}, {"file", "meshes/torus.obj"}, {"material", "bumpy_red"}, {"transform", {{"scale", 0.5}}}},
        {{"type", "cone"}, {"base", {1, 0, 0}}, {"top", {1, 1.2, 0.3}}, {"base_radius", 0.4}, {"top_radius", 0.1}},
        {{"type", "cylinder"}, {"base", {-1, 0, 0.5}}, {"top", {-1, 0.8, 0.5}}, {"radius", 0.3}},
        {{"type", "sphere"}, {"center", {0, 0.3, -1}}, {"radius", 0.3}, {"material", "glass"}},
        {{"type", "disk"}, {"center", {0, 1.5, 1}}, {"normal", {0, -0.3, -1}}, {"radius", 0.4}}};
    auto at = [&](const std::vector<double>& p) {
        const Vec3 q = t.point(Vec3(float(p[0]), float(p[1]), float(p[2])));
        return std::vector<double>{q.x, q.y, q.z};
    };
    auto along = [&](const std::vector<double>& v) {
        const Vec3 q = t.vector(Vec3(float(v[0]), float(v[1]), float(v[2])));
        return std::vector<double>{q.x, q.y, q.z};
    };
    json direct = prototypeObjects;
    direct[0]["transform"] = {{"scale", 0.5}, {"rotate", {{"axis", {0, 1, 0}}, {"degrees", 25}}}, {"translate", {0.3, 0.05, -0.2}}};
    direct[1]["base"] = at(direct[1]["base"]);
    direct[1]["top"] = at(direct[1]["top"]);
    direct[2]["base"] = at(direct[2]["base"]);
    direct[2]["top"] = at(direct[2]["top"]);
    direct[3]["center"] = at(direct[3]["center"]);
    direct[4]["center"] = at(direct[4]["center"]);
    direct[4]["normal"] = along(direct[4]["normal"]);

    json placedDirectly = scene, placedByInstance = scene;
    for (const json& o : direct) placedDirectly["objects"].push_back(o);
    placedByInstance["prototypes"] = {{"group", {{"objects", prototypeObjects}}}};
    placedByInstance["objects"].push_back(
        {{"type", "instance"}, {"prototype", "group"}, {"transform", {{"rotate", {{"axis", {0, 1, 0}}, {"degrees", 25}}}, {"translate", {0.3, 0.05, -0.2}}}}});
    const std::vector<std::string> settings = {"film.width=160", "film.height=120", "render.spp=4"};
    const Rendered a = renderText(placedDirectly.dump(), settings, 2);
    const Rendered b = renderText(placedByInstance.dump(), settings, 2);
    const Agreement g = agreement(*a.film, *b.film);
    EXPECT_LT(g.meanRelativeDifference, 1e-4);
    EXPECT_LT(g.differingFraction, 2e-3);
}

// cones.json with its coordinates rounded to eighths, so that an offset of 2¹⁶ on each axis is
// exact in float: placed there by one instance (camera and lights moved directly) it must render
// as at the origin, up to the rounding of world hit points to the 2⁻⁷ grid there — no acne from
// the rays' trip into object space and back, no darkening, no leaks.
TEST(Instancing, FarFromTheOriginAnInstanceRendersAsAtTheOrigin) {
    std::ifstream in(PENUMBRA_SOURCE_DIR "/scenes/cones.json");
    std::stringstream s;
    s << in.rdbuf();
    json scene = json::parse(s.str(), nullptr, true, true);
    auto eighths = [](json& p) {
        for (int i = 0; i < 3; ++i) p[size_t(i)] = std::round(p[size_t(i)].get<double>() * 8) / 8;
    };
    eighths(scene["camera"]["position"]);
    eighths(scene["camera"]["look_at"]);
    for (json* list : {&scene["lights"], &scene["objects"]})
        for (json& entry : *list)
            for (const char* key : {"corner", "edge_u", "edge_v", "position", "base", "top", "center"})
                if (entry.contains(key)) eighths(entry[key]);
    const Vec3d offset(65536, 32768, -65536);
    json moved = instanced(scene, {{{"type", "instance"}, {"prototype", "all"},
                                    {"matrix", {1, 0, 0, offset.x, 0, 1, 0, offset.y, 0, 0, 1, offset.z}}}});
    auto shift = [&](json& p) {
        for (int i = 0; i < 3; ++i) p[size_t(i)] = p[size_t(i)].get<double>() + offset[size_t(i)];
    };
    shift(moved["camera"]["position"]);
    shift(moved["camera"]["look_at"]);
    for (json& light : moved["lights"]) shift(light.contains("corner") ? light["corner"] : light["position"]);
    const std::vector<std::string> settings = {"film.width=160", "film.height=120", "render.spp=4",
                                               "render.shadow_samples.min=16", "render.shadow_samples.max=16"};
    const Rendered atOrigin = renderText(scene.dump(), settings, 2);
    const Rendered far = renderText(moved.dump(), settings, 2);
    const Agreement g = agreement(*atOrigin.film, *far.film);
    EXPECT_LT(g.meanRelativeDifference, 1e-3);
    EXPECT_LT(g.differingFraction, 0.02);
}

}  // namespace
}  // namespace penumbra
