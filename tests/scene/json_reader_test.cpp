// The scene file's JSON reader (scene/json_document.h): one pass with the elements of "objects"
// built one at a time, the buffered second read when a key follows "objects", --set into the
// elements, and the errors a hostile file gets — deep nesting, duplicate keys, invalid UTF-8,
// numbers out of range — each at its line and column. Numbers convert exactly as strtod does.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "core/error.h"
#include "geometry/analytic_shapes.h"
#include "geometry/sphere.h"
#include "core/parallel.h"
#include "scene/loader.h"

namespace penumbra {
namespace {

std::string loadError(const std::string& text, const std::vector<std::string>& overrides = {}) {
    try {
        loadSceneFromText(text, "j.json", ".", overrides);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "(no error)";
}

std::vector<Sphere> spheres(const LoadedScene& s) {
    std::vector<Sphere> out;
    for (const auto& g : s.scene.geometries)
        if (const auto* set = dynamic_cast<const AnalyticShapes<Sphere>*>(g.get()))
            for (uint32_t i = 0; i < set->primitiveCount(); ++i) out.push_back(set->shape(i));
    return out;
}

const char* kMaterials = R"("materials": {"red": {"type": "matte", "color": [1, 0, 0]}})";
const char* kObjects = R"("objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "red"},
                                      {"type": "sphere", "center": [3, 0, 0], "radius": 2}])";

TEST(JsonReader, ObjectsBeforeTheirMaterialsAreReadBuffered) {
    const LoadedScene streamed = loadSceneFromText(std::string("{") + kMaterials + ", " + kObjects + "}", "a.json", ".");
    const LoadedScene buffered = loadSceneFromText(std::string("{") + kObjects + ", " + kMaterials + "}", "b.json", ".");
    ASSERT_EQ(spheres(streamed).size(), 2u);
    ASSERT_EQ(spheres(buffered).size(), 2u);
    for (size_t i = 0; i < 2; ++i) EXPECT_EQ(spheres(streamed)[i].radius, spheres(buffered)[i].radius);
    EXPECT_EQ(streamed.scene.materialNames, buffered.scene.materialNames);
    // An error in an element is still found, at its place, in either order.
    const std::string bad = R"("objects": [{"type": "sphere", "center": [0, 0, 0], "radius": -1}])";
    EXPECT_EQ(loadError(std::string("{") + bad + ", " + kMaterials + "}"),
              "j.json:1:64: /objects/0/radius: expected a number > 0, got -1");
    EXPECT_EQ(loadError(std::string("{") + kMaterials + ", " + bad + "}"),
              "j.json:1:125: /objects/0/radius: expected a number > 0, got -1");
}

TEST(JsonReader, OverridesReachTheElements) {
    const std::string text = std::string("{") + kMaterials + ", " + kObjects + "}";
    const LoadedScene s = loadSceneFromText(text, "o.json", ".", {"objects.1.radius=5"});
    EXPECT_EQ(spheres(s)[1].radius, 5.0);
    const LoadedScene whole = loadSceneFromText(
        text, "o.json", ".", {R"(objects.0={"type": "sphere", "center": [1, 1, 1], "radius": 0.5})"});
    EXPECT_EQ(spheres(whole)[0].radius, 0.5);
    const LoadedScene replaced = loadSceneFromText(
        text, "o.json", ".", {R"(objects=[{"type": "sphere", "center": [1, 1, 1], "radius": 7}])"});
    ASSERT_EQ(spheres(replaced).size(), 1u);
    EXPECT_EQ(spheres(replaced)[0].radius, 7.0);
    EXPECT_EQ(loadError(text, {"objects.9.radius=1"}),
              "j.json: --set \"objects.9.radius=1\": \"9\" is not an index of that array (size 2)");
    EXPECT_EQ(loadError(text, {"objects.1.radius=-5"}),
              "j.json (--set objects.1.radius=-5): /objects/1/radius: expected a number > 0, got -5");
}

TEST(JsonReader, HostileFilesGetPositionedErrors) {
    EXPECT_EQ(loadError(std::string(100000, '[') + std::string(100000, ']')),
              "j.json:1:1: /: expected an object {...} at the top of a scene file, got an array");
    EXPECT_EQ(loadError(R"({"film": {"width": 64, "width": 32}})"), "j.json:1:24: /film/width: duplicate key \"width\"");
    EXPECT_EQ(loadError("{\"output\": {\"path\": \"a\xff.exr\"}}"), "j.json:1:23: not UTF-8 text (an invalid byte sequence here)");
    EXPECT_EQ(loadError("{// \xc3\xa9t\xc3\xa9 is fine, \xed\xa0\x80 (a surrogate) is not\n}"),
              "j.json:1:18: not UTF-8 text (an invalid byte sequence here)");
    EXPECT_EQ(loadError("{\"camera\": {\"vfov\": 1e999}}"), "j.json:1:21: number out of range (not a finite double)");
    EXPECT_EQ(loadError(""), "j.json:1:1: syntax error: The document is empty");
    EXPECT_EQ(loadError("{} {}"), "j.json:1:4: syntax error: The document root must not be followed by other values");
    EXPECT_EQ(loadError("[1, 2]"), "j.json:1:1: /: expected an object {...} at the top of a scene file, got an array");
}

// Nesting past the limit names where it happened, the innermost key included, in the file's
// sections, in elements of "objects" (streamed and buffered) and below the top object.
TEST(JsonReader, DeepNestingNamesItsKeyPath) {
    const std::string deep = std::string(100000, '[') + "1" + std::string(100000, ']');
    const std::string inFilm = loadError("{\"film\": " + deep + "}");
    EXPECT_EQ(inFilm.rfind("j.json:1:73: /film/0/0/0/", 0), 0u) << inFilm;
    EXPECT_NE(inFilm.find(": nesting deeper than 64 levels (inside the value of \"film\")"), std::string::npos) << inFilm;
    const std::string inVfov = loadError("{\"camera\": {\"vfov\": " + deep + "}}");
    EXPECT_NE(inVfov.find("/camera/vfov/0/0"), std::string::npos) << inVfov;
    EXPECT_NE(inVfov.find("(inside the value of \"vfov\")"), std::string::npos) << inVfov;
    std::string objects;
    for (int i = 0; i < 100000; ++i) objects += "{\"a\":";
    objects += "1" + std::string(100000, '}');
    const std::string inObjects = loadError(objects);
    EXPECT_NE(inObjects.find("/a/a/a/"), std::string::npos) << inObjects;
    EXPECT_NE(inObjects.find("(inside the value of \"a\")"), std::string::npos) << inObjects;
    const std::string inElement = loadError("{\"objects\": [{\"type\": " + deep + "}]}");
    EXPECT_NE(inElement.find("/objects/0/type/0/0"), std::string::npos) << inElement;
    // An element read again after a key that follows "objects" (the buffered read) stays bounded.
    const std::string buffered = loadError("{\"objects\": [" + deep + "], \"film\": {}}");
    EXPECT_NE(buffered.find("nesting deeper than 64 levels"), std::string::npos) << buffered;
    EXPECT_EQ(loadError(R"({"objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "radius": 2}]})"),
              "j.json:1:67: /objects/0/radius: duplicate key \"radius\"");
}

// A byte-order mark is skipped (columns count from after it); a NUL byte anywhere is refused,
// also after the closing brace, where RapidJSON alone would stop reading.
TEST(JsonReader, ByteOrderMarkAndNulBytes) {
    EXPECT_EQ(loadSceneFromText("\xEF\xBB\xBF{\"film\": {\"width\": 32}}", "b.json", ".").film.width, 32);
    EXPECT_EQ(loadError("\xEF\xBB\xBF{\"film\": {\"width\": 0}}"),
              "j.json:1:20: /film/width: expected an integer 1…65536, got 0");
    EXPECT_EQ(loadError(std::string("{\"film\": {}}\0\0", 15)),
              "j.json:1:13: a NUL byte, which JSON text cannot contain (is this a scene file?)");
    EXPECT_EQ(loadError(R"({"output": {"path": "a\u0000b.exr"}})"),
              "j.json:1:21: /output/path: the string contains a NUL character (\\u0000), which no name or path can hold");
    EXPECT_EQ(loadError(R"({"objects": [{"type": "mesh", "file": "cube.obj\u0000junk"}]})"),
              "j.json:1:39: /objects/0/file: the string contains a NUL character (\\u0000), which no name or path can hold");
}

// The NUL and UTF-8 checks run chunk by chunk on the workers: a text of many chunks, with
// sequences of every length lying across every chunk boundary (9 bytes a round against
// power-of-two chunks), is as valid as in one piece; the first finding in the text is reported,
// a NUL before any invalid sequence, also a stray continuation byte in the middle of a run of
// multi-byte characters longer than a chunk.
TEST(JsonReader, LargeTextsAreCheckedAsOnePiece) {
    std::string run;  // é € 𝄞: 2, 3 and 4 bytes
    while (run.size() < (size_t(3) << 20)) run += "\xc3\xa9\xe2\x82\xac\xf0\x9d\x84\x9e";
    const std::string film = "\"film\": {\"width\": 32}}";
    for (int threads : {1, 2}) {
        const ThreadLimit limit(threads);
        EXPECT_EQ(loadSceneFromText("{// " + run + "\n" + film, "b.json", ".").film.width, 32);
        EXPECT_EQ(loadError("{// " + run + "\n// \xff\n// " + run + "\xff\n" + film),
                  "j.json:2:4: not UTF-8 text (an invalid byte sequence here)");
        EXPECT_EQ(loadError("{// " + run + "\n// \xff\n// " + run + std::string(1, '\0') + "\n" + film),
                  "j.json:3:" + std::to_string(4 + run.size() / 3) +
                      ": a NUL byte, which JSON text cannot contain (is this a scene file?)");
        std::string stray = run;
        const size_t round = 150000;
        stray[9 * round] = '\x80';
        EXPECT_EQ(loadError("{// " + stray + "\n" + film),
                  "j.json:1:" + std::to_string(5 + 3 * round) + ": not UTF-8 text (an invalid byte sequence here)");
    }
}

// The reader scans plain elements of "objects" itself and leaves the rest to RapidJSON
// (json_document.cpp): both give the same objects and the same errors at the same places.
// A comment at the end of an element sends it to RapidJSON without moving anything before it.
TEST(JsonReader, ScannedElementsReadAsRapidJsonReadsThem) {
    const std::string sphere = R"({"type": "sphere", "center": [0.1, -2.5, 3],)" "\n\t\r "
                               R"("radius": 0.30000000000000004, "material": "red", "name": "b\u00e4ll")";
    for (const std::string& end : {std::string("}"), std::string("/* RapidJSON */}")}) {
        const LoadedScene s = loadSceneFromText(std::string("{") + kMaterials + ", \"objects\": [" + sphere + end + "]}", "s.json", ".");
        ASSERT_EQ(spheres(s).size(), 1u);
        EXPECT_EQ(spheres(s)[0].local.centre.x, double(0.1f));
        EXPECT_EQ(spheres(s)[0].local.centre.y, -2.5);
        EXPECT_EQ(spheres(s)[0].radius, double(0.30000000000000004f));
        const std::string bad = R"({"objects": [{"type": "sphere", "center": [0, 0, 0], "radius": -0.5, "x": {"y": [false, null, {}]})";
        EXPECT_EQ(loadError(bad + end + "]}"), "j.json:1:64: /objects/0/radius: expected a number > 0, got -0.5");
    }
    // Its numbers are the ones RapidJSON's literals convert to (json_number.h), over literals of
    // 1 to 25 digits, with leading zeros in either part, signs and negative zero.
    std::mt19937_64 random(7);
    std::string plain, viaRapidJson;
    for (int i = 0; i < 3000; ++i) {
        std::string center;
        for (int k = 0; k < 3; ++k) {
            std::string digits = std::to_string(random() % 1000000007) + std::to_string(random()) + std::to_string(random());
            const size_t whole = random() % 4, fraction = 1 + random() % 21;
            std::string literal = (random() % 3 == 0 ? "-" : "") + (whole == 0 ? "0" : digits.substr(0, whole)) + "." +
                                  std::string(random() % 3 == 0 ? random() % 8 : 0, '0') + digits.substr(whole, fraction);
            if (i == 0 && k == 0) literal = "-0.0";
            center += (k ? ", " : "") + literal;
        }
        const std::string element = R"({"type": "sphere", "center": [)" + center + R"(], "radius": 1)";
        plain += (i ? ", " : "") + element + "}";
        viaRapidJson += (i ? ", " : "") + element + "/**/}";
    }
    const std::vector<Sphere> scanned = spheres(loadSceneFromText("{\"objects\": [" + plain + "]}", "s.json", "."));
    const std::vector<Sphere> parsed = spheres(loadSceneFromText("{\"objects\": [" + viaRapidJson + "]}", "s.json", "."));
    ASSERT_EQ(scanned.size(), 3000u);
    ASSERT_EQ(parsed.size(), 3000u);
    for (size_t i = 0; i < 3000; ++i)
        for (size_t k = 0; k < 3; ++k) {
            const double a = scanned[i].local.centre[k], b = parsed[i].local.centre[k];
            ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "sphere " << i << " coordinate " << k;
        }
    EXPECT_TRUE(std::signbit(scanned[0].local.centre.x));
    // What the scan leaves to RapidJSON: an escape, an exponent, a long literal; and every error.
    const std::string head = R"({"objects": [{"type": "sphere", "center": [0, 0, 0], )";
    for (const char* radius : {R"("r\u0061dius": 2)", R"("radius": 2e0)", R"("radius": 2.0000000000000000000000000000000000000000000000)"}) {
        const LoadedScene s = loadSceneFromText(head + radius + "}]}", "s.json", ".");
        ASSERT_EQ(spheres(s).size(), 1u) << radius;
        EXPECT_EQ(spheres(s)[0].radius, 2.0f) << radius;
    }
    EXPECT_EQ(loadError(R"({"objects": [{"type": "sphere",}]})"), "j.json:1:32: syntax error: Missing a name for object member");
    EXPECT_EQ(loadError(R"({"objects": [{"type": "sphere", "radius": 01}]})"),
              "j.json:1:44: syntax error: Missing a comma or '}' after an object member");
    EXPECT_EQ(loadError(R"({"objects": [{"type": "sphere", "radius": 1.}]})"), "j.json:1:45: syntax error: Miss fraction part in number");
    EXPECT_EQ(loadError(R"({"objects": [{"type": "sphere", "radius": tru}]})"), "j.json:1:46: syntax error: Invalid value");
    EXPECT_EQ(loadError(R"({"objects": [{"type": "sphere", "radius": [1,]}]})"), "j.json:1:46: syntax error: Invalid value");
    EXPECT_EQ(loadError("{\"objects\": [{\"type\": \"sph\tere\"}]}"), "j.json:1:27: syntax error: Invalid escape character in string");
    EXPECT_EQ(loadError(head + R"("radius": 1e400}]})"), "j.json:1:64: number out of range (not a finite double)");
    EXPECT_EQ(loadError(head + R"("radius": 1})"), "j.json:1:66: syntax error: Missing a comma or ']' after an array element");
}

// --set paths: every segment between dots must be a key; a value that is not UTF-8 names the key.
TEST(JsonReader, OverridePathsAreChecked) {
    for (const char* bad : {"render.spp.=1", ".render.spp=1", "render..spp=1"})
        EXPECT_EQ(loadError("{}", {bad}), std::string("j.json: --set \"") + bad +
                                             "\": an empty key in the path (a leading, trailing or doubled dot)");
    EXPECT_EQ(loadError("{}", {"camera.vfov=\xff"}), "j.json: --set \"camera.vfov=\xff\": /camera/vfov: the value is not UTF-8 text");
}

TEST(JsonReader, NumbersAreTheDoublesStrtodGives) {
    // Literals where a fast, not correctly rounded conversion goes wrong (long mantissas,
    // halfway cases, the edges of the float range); each must become float(strtod(literal)).
    for (const std::string literal :
         {"0.1", "1e-7", "9007199254740993", "0.30000000000000004441", "1.00000005960464477539062500001",
          "3.4028234663852886e38", "1.1754943508222875e-38", "123456789012345678901234567890",
          "0.000000000000000000000000000000000001", "2.5000000000000000000000000000000000000000000001"}) {
        const LoadedScene s = loadSceneFromText("{\"render\": {\"throughput_cutoff\": " + literal + "}}", "n.json", ".");
        EXPECT_EQ(s.render.throughputCutoff, float(std::strtod(literal.c_str(), nullptr))) << literal;
    }
    // A float denormal, or a double that is no float at all (2.2e-308 would become 0), is refused.
    EXPECT_NE(loadError(R"({"camera": {"position": [7.0064923216240854e-46, 5, 5]}})")
                  .find("/camera/position/0: 7.0064923216240854e-46 is too close to 0"),
              std::string::npos);
    EXPECT_NE(loadError(R"({"camera": {"vfov": 2.2250738585072011e-308}})").find("too close to 0"), std::string::npos);
}

// Many elements: handed to the loader on a second thread in batches (or on one thread under a
// thread limit of 1). The result, and the first error, must not depend on which.
std::string manySpheres(size_t count, size_t bad) {
    std::string objects;
    for (size_t i = 0; i < count; ++i)
        objects += std::string(i ? ",\n" : "") + R"({"type": "sphere", "center": [)" + std::to_string(i) + R"(, 0, 0], "radius": )" +
                   (i == bad ? "-1" : "0.5") + ", \"material\": \"red\"}";
    return objects;
}

TEST(JsonReader, ManyObjectsLoadTheSameOnOneThreadOrTwo) {
    const std::string text = std::string("{") + kMaterials + ", \"objects\": [" + manySpheres(5000, 5000) + "]}";
    std::vector<Sphere> one, two;
    {
        const ThreadLimit limit(1);
        one = spheres(loadSceneFromText(text, "m.json", "."));
    }
    {
        const ThreadLimit limit(2);
        two = spheres(loadSceneFromText(text, "m.json", "."));
    }
    ASSERT_EQ(one.size(), 5000u);
    ASSERT_EQ(two.size(), 5000u);
    for (size_t i = 0; i < one.size(); ++i) ASSERT_EQ(one[i].local.centre, two[i].local.centre) << i;
    EXPECT_EQ(two[4321].local.centre.x, 4321.0);
    // The first bad element is the error, on either thread count, streamed or buffered.
    const std::string bad = std::string("{") + kMaterials + ", \"objects\": [" + manySpheres(5000, 3333) + "]}";
    const std::string badFirst = std::string("{\"objects\": [") + manySpheres(5000, 3333) + "], " + kMaterials + "}";
    for (int threads : {1, 2}) {
        const ThreadLimit limit(threads);
        EXPECT_EQ(loadError(bad), "j.json:3334:54: /objects/3333/radius: expected a number > 0, got -1") << threads;
        EXPECT_EQ(loadError(badFirst), "j.json:3334:54: /objects/3333/radius: expected a number > 0, got -1") << threads;
    }
}

}  // namespace
}  // namespace penumbra
