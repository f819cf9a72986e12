// The "prototypes" section and the "instance" / "instance_set" objects: what they build, and the
// errors a user gets — each with the key path and what is allowed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "geometry/instance_set.h"
#include "scene/loader.h"

namespace penumbra {
namespace {

LoadedScene load(const std::string& text) { return loadSceneFromText(text, "test.json", PENUMBRA_SOURCE_DIR "/scenes"); }

std::string loadError(const std::string& text) {
    try {
        load(text);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "(no error)";
}

const std::string kPrototypes = R"("prototypes": {"tree": {"objects": [
    {"type": "cone", "base": [0, 0, 0], "top": [0, 2, 0], "base_radius": 0.5, "top_radius": 0},
    {"type": "cylinder", "base": [0, -0.5, 0], "top": [0, 0, 0], "radius": 0.1},
    {"type": "mesh", "file": "meshes/cube.obj"}]}})";

std::string withObjects(const std::string& objects) { return "{" + kPrototypes + R"(, "objects": [)" + objects + "]}"; }

TEST(InstancingParse, PrototypesHoldTheirGeometryAndInstancesShareOneSet) {
    const LoadedScene s = load(withObjects(R"({"type": "instance", "prototype": "tree"},
        {"type": "instance", "prototype": "tree", "transform": {"translate": [3, 0, 0]}},
        {"type": "instance", "prototype": "tree", "matrix": [2, 0, 0, 1, 0, 2, 0, 2, 0, 0, 2, 3]})"));
    ASSERT_EQ(s.scene.prototypes.size(), 1u);
    const Prototype& tree = *s.scene.prototypes[0];
    EXPECT_EQ(tree.name, "tree");
    EXPECT_EQ(tree.geometries.size(), 3u);  // cones, cylinders, the mesh
    EXPECT_EQ(tree.primitiveCount(), 2u + 12u);
    EXPECT_LE(tree.bounds.lo.y, -0.5f);  // shapes' boxes are padded by their error bounds
    EXPECT_GT(tree.bounds.lo.y, -0.51f);
    EXPECT_GE(tree.bounds.hi.y, 2.0f);
    ASSERT_EQ(s.scene.geometries.size(), 1u);
    const auto& set = dynamic_cast<const InstanceSet&>(*s.scene.geometries[0]);
    EXPECT_EQ(set.primitiveCount(), 3u);
    EXPECT_TRUE(set.placement(0).isIdentity());
    EXPECT_EQ(set.placement(1).rows()[3], 3.0f);
    EXPECT_EQ(set.placement(2).rows()[0], 2.0f);
    EXPECT_EQ(set.placement(2).rows()[11], 3.0f);
    // Instance 2 doubles the tree and moves it by (1, 2, 3): its box is the tree's, so mapped.
    EXPECT_LE(set.bounds(2).lo.y, 2 * -0.5f + 2);
    EXPECT_GE(set.bounds(2).hi.y, 2 * 2.0f + 2);
}

TEST(InstancingParse, AnUnusedPrototypeAddsNoGeometryToTheScene) {
    const LoadedScene s = load(withObjects(""));
    EXPECT_EQ(s.scene.prototypes.size(), 1u);
    EXPECT_TRUE(s.scene.geometries.empty());
}

TEST(InstancingParse, ErrorsNameTheKeyAndWhatIsAllowed) {
    std::string e = loadError(withObjects(R"({"type": "instance", "prototype": "tre"})"));
    EXPECT_NE(e.find("/objects/0/prototype"), std::string::npos) << e;
    EXPECT_NE(e.find("unknown prototype \"tre\""), std::string::npos) << e;
    EXPECT_NE(e.find("did you mean \"tree\""), std::string::npos) << e;

    e = loadError(R"({"prototypes": {"a": {"objects": [{"type": "instance", "prototype": "a"}]}}})");
    EXPECT_NE(e.find("/prototypes/a/objects/0"), std::string::npos) << e;
    EXPECT_NE(e.find("one level deep"), std::string::npos) << e;

    e = loadError(withObjects(R"({"type": "instance", "prototype": "tree", "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]})"));
    EXPECT_NE(e.find("/objects/0/matrix"), std::string::npos) << e;
    EXPECT_NE(e.find("singular"), std::string::npos) << e;

    e = loadError(withObjects(R"({"type": "instance", "prototype": "tree", "matrix": [1, 0, 0]})"));
    EXPECT_NE(e.find("12 numbers"), std::string::npos) << e;

    e = loadError(withObjects(R"({"type": "instance", "prototype": "tree", "transform": {}, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]})"));
    EXPECT_NE(e.find("either \"transform\" or \"matrix\""), std::string::npos) << e;

    e = loadError(withObjects(R"({"type": "instance", "prototype": "tree", "transform": {"scale": 3e38}})"));
    EXPECT_NE(e.find("beyond float range"), std::string::npos) << e;

    e = loadError(R"({"prototypes": {"a": {}}})");
    EXPECT_NE(e.find("/prototypes/a"), std::string::npos) << e;
    EXPECT_NE(e.find("objects"), std::string::npos) << e;

    e = loadError(R"({"prototypes": {"a": {"objects": [], "lights": []}}})");
    EXPECT_NE(e.find("/prototypes/a/lights"), std::string::npos) << e;

    e = loadError(R"({"prototypes": [1]})");
    EXPECT_NE(e.find("/prototypes"), std::string::npos) << e;
}

// A float32 .npy of rows × 12, as numpy.save writes it.
std::string writeNpy(const std::string& name, const std::vector<float>& values, const std::string& shape) {
    const std::string path = (std::filesystem::temp_directory_path() / ("penumbra_instancing_parse_" + name + ".npy")).string();
    std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': " + shape + ", }";
    while ((10 + header.size() + 1) % 64 != 0) header += ' ';
    header += '\n';
    std::ofstream out(path, std::ios::binary);
    const uint16_t length = uint16_t(header.size());
    out.write("\x93NUMPY\x01\x00", 8);
    out.write(reinterpret_cast<const char*>(&length), 2);
    out << header;
    out.write(reinterpret_cast<const char*>(values.data()), std::streamsize(values.size() * sizeof(float)));
    return path;
}

TEST(InstancingParse, InstanceSetRowsAreCheckedOneByOne) {
    std::vector<float> rows = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0,  //
                               1, 0, 0, 5, 0, 1, 0, 0, 0, 0, 1, 0,  //
                               0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    const std::string bad = writeNpy("singular", rows, "(3, 12)");
    std::string e = loadError(withObjects(R"({"type": "instance_set", "prototype": "tree", "matrix": ")" + bad + "\"}"));
    EXPECT_NE(e.find("/objects/0"), std::string::npos) << e;
    EXPECT_NE(e.find("row 2"), std::string::npos) << e;
    EXPECT_NE(e.find("singular"), std::string::npos) << e;

    rows.resize(24);
    const std::string good = writeNpy("two", rows, "(2, 12)");
    const LoadedScene s = load(withObjects(R"({"type": "instance_set", "prototype": "tree", "matrix": ")" + good + "\"}"));
    EXPECT_EQ(s.scene.geometries.at(0)->primitiveCount(), 2u);

    const std::string wide = writeNpy("wide", rows, "(3, 8)");
    e = loadError(withObjects(R"({"type": "instance_set", "prototype": "tree", "matrix": ")" + wide + "\"}"));
    EXPECT_NE(e.find("/objects/0/matrix"), std::string::npos) << e;
    EXPECT_NE(e.find("shape (N, 12)"), std::string::npos) << e;

    rows[3] = std::nanf("");
    const std::string nan = writeNpy("nan", rows, "(2, 12)");
    e = loadError(withObjects(R"({"type": "instance_set", "prototype": "tree", "matrix": ")" + nan + "\"}"));
    EXPECT_NE(e.find("row 0"), std::string::npos) << e;
    EXPECT_NE(e.find("not a finite"), std::string::npos) << e;

    e = loadError(withObjects(R"({"type": "instance_set", "prototype": "tree", "matrix": ")" + good + R"(", "material": "x"})"));
    EXPECT_NE(e.find("/objects/0/material"), std::string::npos) << e;
    for (const std::string& p : {bad, good, wide, nan}) std::filesystem::remove(p);
}

}  // namespace
}  // namespace penumbra
