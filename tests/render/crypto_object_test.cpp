// Object names (a `name` key on every object, defaults, bulk rows and instanced objects, duplicates
// refused with both places) and the object AOVs: object_id and crypto_object on a scene of single
// objects, a sphere_set, two instances and an instance_set, read back by the specification's
// decoder (support/cryptomatte_decoder.h) — the manifest names every object with its spec id, and
// at one sample per pixel the matte of each object is exactly its object_id mask; at 16 samples
// the mattes of a pixel sum to its coverage.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "scene/loader.h"
#include "support/cli_fixture.h"
#include "support/cryptomatte_decoder.h"

namespace penumbra {
namespace {

// A float32 .npy file (format 1.0, the header padded to 64 bytes) of `shape` holding `values`.
void writeNpy(const std::string& path, const std::string& shape, const std::vector<float>& values) {
    std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': " + shape + ", }";
    while ((10 + header.size() + 1) % 64 != 0) header += ' ';
    header += '\n';
    std::ofstream out(path, std::ios::binary);
    out.write("\x93NUMPY\x01\x00", 8);
    const char length[2] = {char(header.size() & 0xff), char(header.size() >> 8)};
    out.write(length, 2);
    out << header;
    out.write(reinterpret_cast<const char*>(values.data()), std::streamsize(values.size() * sizeof(float)));
}

// Seen from above: a floor, three balls of a sphere_set, a cone, and a prototype of a ball and a
// disk placed by two instances (one named) and the two rows of an instance_set.
std::string objectScene(const std::string& dir, int spp) {
    writeNpy(dir + "/centers.npy", "(3, 3)", {-0.7f, 0.15f, -0.7f, 0, 0.15f, -0.7f, 0.7f, 0.15f, -0.7f});
    writeNpy(dir + "/radii.npy", "(3,)", {0.15f, 0.15f, 0.15f});
    writeNpy(dir + "/rows.npy", "(2, 12)", {1, 0, 0, 0.55f, 0, 1, 0, 0, 0, 0, 1, 0.15f,  //
                                            1, 0, 0, 0.55f, 0, 1, 0, 0, 0, 0, 1, 0.75f});
    return R"({
      "film": {"width": 32, "height": 32},
      "camera": {"position": [0, 2, 0], "look_at": [0, 0, 0], "up": [0, 0, 1], "vfov": 60},
      "render": {"spp": )" + std::to_string(spp) + R"(},
      "lights": [{"type": "point", "position": [0, 3, 0], "intensity": 5}],
      "output": {"aovs": ["crypto_object", "object_id"]},
      "prototypes": {"pair": {"objects": [
        {"type": "sphere", "center": [0, 0.12, 0], "radius": 0.12, "name": "top"},
        {"type": "disk", "center": [0.3, 0.02, 0], "normal": [0, 1, 0], "radius": 0.12}]}},
      "objects": [
        {"type": "quad", "corner": [-10, 0, -10], "edge_u": [0, 0, 20], "edge_v": [20, 0, 0], "name": "floor"},
        {"type": "sphere_set", "center": ")" + dir + R"(/centers.npy", "radius": ")" + dir + R"(/radii.npy", "name": "balls"},
        {"type": "cone", "base": [0, 0, 0], "top": [0, 0.3, 0], "base_radius": 0.15, "top_radius": 0},
        {"type": "instance", "prototype": "pair", "transform": {"translate": [-0.75, 0, 0.4]}, "name": "left"},
        {"type": "instance", "prototype": "pair", "transform": {"translate": [-0.2, 0, 0.5]}},
        {"type": "instance_set", "prototype": "pair", "matrix": ")" + dir + R"(/rows.npy", "name": "row"}]})";
}

// The names the documented rule gives (scenes/README.md, "Object names"), in object-index order.
const std::vector<std::string> kNames = {"floor",        "balls[0]",        "balls[1]",        "balls[2]",
                                         "cone_2",       "left/top",        "left/disk_1",     "pair_1/top",
                                         "pair_1/disk_1", "row[0]/top",     "row[0]/disk_1",   "row[1]/top",
                                         "row[1]/disk_1"};

class CryptoObject : public CliFixture {
  protected:
    Decoded render(int spp) {
        write("objects.json", objectScene(dir_.string(), spp));
        const CliResult r = invoke(path("objects.json") + " -q -o " + path("objects.exr"));
        EXPECT_EQ(r.status, 0) << r.err;
        return decodeCryptomatte(path("objects.exr"), "CryptoObject");
    }
    std::string loadError(const std::string& objects, const std::string& prototypes = "{}") {
        try {
            loadSceneFromText(R"({"prototypes": )" + prototypes + R"(, "objects": [)" + objects + "]}", "names.json", ".");
        } catch (const Error& e) {
            return e.what();
        }
        return "(no error)";
    }
};

TEST_F(CryptoObject, NamesFollowTheDocumentedRule) {
    const LoadedScene scene = loadSceneFromText(objectScene(dir_.string(), 1), "objects.json", ".");
    EXPECT_EQ(scene.scene.objects.all(), kNames);
}

TEST_F(CryptoObject, DuplicateAndMalformedNamesAreRefusedWithBothPlaces) {
    const std::string sphere = R"({"type": "sphere", "center": [0, 0, 0], "radius": 1)";
    std::string e = loadError(sphere + R"(, "name": "a"},
)" + sphere + R"(, "name": "a"})");
    EXPECT_NE(e.find("names.json:2:"), std::string::npos) << e;  // the second "name"
    EXPECT_NE(e.find("object name \"a\" is taken: /objects/0 has it"), std::string::npos) << e;
    // A given name against a later default one: object 1's default is "sphere_1".
    e = loadError(sphere + R"(, "name": "sphere_1"}, )" + sphere + "}");
    EXPECT_NE(e.find("the default object name \"sphere_1\" is taken"), std::string::npos) << e;
    // An instance's default against a given name.
    const std::string prototype = R"({"p": {"objects": [)" + sphere + "}]}}";
    e = loadError(sphere + R"(, "name": "p_0"}, {"type": "instance", "prototype": "p"})", prototype);
    EXPECT_NE(e.find("the default object name \"p_0\" is taken"), std::string::npos) << e;
    // A given name against an earlier default one (defaults are kept compactly until a given name
    // of their shape comes), and a default against a default: a prototype named like an object
    // type numbers its instances' defaults as the type numbers entries.
    e = loadError(sphere + "}, " + sphere + R"(, "name": "sphere_0"})");
    EXPECT_NE(e.find("object name \"sphere_0\" is taken: /objects/0 has it"), std::string::npos) << e;
    EXPECT_EQ(loadError(sphere + "}, " + sphere + R"(, "name": "sphere_01"})"), "(no error)");
    e = loadError(sphere + R"(}, {"type": "instance", "prototype": "sphere"})",
                  R"({"sphere": {"objects": [)" + sphere + "}]}}");
    EXPECT_NE(e.find("the default object name \"sphere_0\" is taken: /objects/0 has it"), std::string::npos) << e;
    // Prototypes have names of their own: the same name inside and outside is no duplicate.
    EXPECT_EQ(loadError(sphere + R"(, "name": "s"}, {"type": "instance", "prototype": "p"})",
                        R"({"p": {"objects": [)" + sphere + R"(, "name": "s"}]}})"),
              "(no error)");
    for (const char* bad : {"", "a/b", "rows[1]", "x]"}) {
        e = loadError(sphere + R"(, "name": ")" + bad + "\"}");
        EXPECT_NE(e.find("/objects/0/name: object name \"" + std::string(bad) + "\" must be non-empty, without '/'"),
                  std::string::npos)
            << e;
    }
}

TEST_F(CryptoObject, OneSampleMattesAreTheObjectIdMasks) {
    const Decoded d = render(1);
    EXPECT_EQ(d.name, "CryptoObject");
    EXPECT_EQ(d.hash, "MurmurHash3_32");
    EXPECT_EQ(d.conversion, "uint32_to_float32");
    ASSERT_EQ(d.manifest.size(), kNames.size());
    for (const std::string& name : kNames) {
        uint32_t bits;
        const float id = specId(name);
        std::memcpy(&bits, &id, 4);
        EXPECT_EQ(d.manifest.count(name) ? d.manifest.at(name) : "(none)", hex8(bits)) << name;
    }
    std::vector<int> pixelsOf(kNames.size(), 0);
    for (int y = 0; y < d.spec.height; ++y)
        for (int x = 0; x < d.spec.width; ++x) {
            const float index = d.at(x, y, "object_id.Y");
            ASSERT_TRUE(index >= 0 && index < float(kNames.size()) && index == float(int(index))) << index;
            ++pixelsOf[size_t(index)];
            for (size_t k = 0; k < kNames.size(); ++k)
                EXPECT_EQ(d.matte(x, y, kNames[k]), k == size_t(index) ? 1.0f : 0.0f) << kNames[k] << " at " << x << "," << y;
        }
    // Every object is seen, so every kind's mapping (quads, shapes, bulk rows, instances) was tested.
    for (size_t k = 0; k < kNames.size(); ++k) EXPECT_GT(pixelsOf[k], 0) << kNames[k];
}

TEST_F(CryptoObject, MattesOfAPixelSumToItsCoverage) {
    const Decoded d = render(16);
    int mixed = 0;
    for (int y = 0; y < d.spec.height; ++y)
        for (int x = 0; x < d.spec.width; ++x) {
            const std::vector<std::pair<float, float>> ranks = d.ranks(x, y);
            float sum = 0;
            for (const std::string& name : kNames) sum += d.matte(x, y, name);
            if (ranks.size() < 6) {
                EXPECT_NEAR(sum, 1.0f, 1e-6) << x << "," << y;  // the floor is everywhere
            }
            for (size_t r = 1; r < ranks.size(); ++r) EXPECT_GE(ranks[r - 1].second, ranks[r].second);
            // The nearest sample's object is one of those the pixel's samples saw.
            EXPECT_GT(d.matte(x, y, kNames[size_t(d.at(x, y, "object_id.Y"))]), 0.0f) << x << "," << y;
            mixed += ranks.size() > 1;
        }
    EXPECT_GT(mixed, 20);
}

}  // namespace
}  // namespace penumbra
