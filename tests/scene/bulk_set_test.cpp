// Bulk primitive sets from .npy columns (scene/npy_array.h, scene/bulk_set.h): what a valid set
// builds (float32 and float64 columns give the same shapes, per-row materials), and the error a
// malformed column gets — the file, the row or the header field, and what is wanted. The files are
// written here byte by byte as the .npy format specification describes them (not by tools/bulk.py,
// whose output the BulkSets.RenderAsTheirObjects test covers).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/error.h"
#include "geometry/analytic_shapes.h"
#include "geometry/cone.h"
#include "scene/loader.h"

namespace penumbra {
namespace {

namespace fs = std::filesystem;

// This process's folder of test files, removed at exit.
const fs::path& folder() {
    static const struct Folder {
        fs::path path = fs::temp_directory_path() / ("penumbra_bulk_set_test_" + std::to_string(::getpid()));
        Folder() { fs::create_directories(path); }
        ~Folder() { fs::remove_all(path); }
    } dir;
    return dir.path;
}

// A .npy file: magic, version 1.0, the header dict padded to 64 bytes, then `data` as given.
std::string npy(const std::string& name, const std::string& descr, const std::string& shape, const std::string& data,
                const std::string& fortran = "False", const std::string& magic = "\x93NUMPY") {
    std::string header = "{'descr': '" + descr + "', 'fortran_order': " + fortran + ", 'shape': " + shape + ", }";
    while ((10 + header.size() + 1) % 64 != 0) header += ' ';
    header += '\n';
    const fs::path path = folder() / (name + ".npy");
    std::ofstream out(path, std::ios::binary);
    out.write(magic.data(), std::streamsize(magic.size()));
    out.write("\x01\x00", 2);
    const char length[2] = {char(header.size() & 0xff), char(header.size() >> 8)};
    out.write(length, 2);
    out << header << data;
    return path.string();
}

template <typename T>
std::string bytes(const std::vector<T>& values) {
    std::string s(values.size() * sizeof(T), '\0');
    std::memcpy(s.data(), values.data(), s.size());
    return s;
}

// Three cones; `points` are the base (and, shifted up by 2, the top) of each.
struct Columns {
    std::string base, top, baseRadius, topRadius;
};
template <typename T>
Columns columns(const std::string& prefix, const std::string& descr) {
    const std::vector<T> base = {0, 0, 0, 3, 0, 0, 0, 0, 3};
    std::vector<T> top = base;
    for (size_t i = 1; i < top.size(); i += 3) top[i] += 2;
    return {npy(prefix + "base", descr, "(3, 3)", bytes(base)), npy(prefix + "top", descr, "(3, 3)", bytes(top)),
            npy(prefix + "br", descr, "(3,)", bytes(std::vector<T>{1, 0.5, 0.25})),
            npy(prefix + "tr", descr, "(3,)", bytes(std::vector<T>{0, 0.25, 0}))};
}

std::string scene(const Columns& c, const std::string& extra = R"("material": "a")") {
    return R"({"materials": {"a": {"type": "matte"}, "b": {"type": "matte", "color": [1, 0, 0]}},
               "objects": [{"type": "cone_set", "base": ")" + c.base + R"(", "top": ")" + c.top +
           R"(", "base_radius": ")" + c.baseRadius + R"(", "top_radius": ")" + c.topRadius + "\", " + extra + "}]}";
}

LoadedScene load(const std::string& text) { return loadSceneFromText(text, "bulk.json", PENUMBRA_SOURCE_DIR "/scenes"); }

std::string loadError(const std::string& text) {
    try {
        load(text);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

const AnalyticShapes<Cone>& cones(const LoadedScene& s) {
    for (const auto& g : s.scene.geometries)
        if (const auto* c = dynamic_cast<const AnalyticShapes<Cone>*>(g.get())) return *c;
    throw std::runtime_error("no cones in the scene");
}

TEST(BulkSets, Float32AndFloat64ColumnsBuildTheSameCones) {
    const LoadedScene f32 = load(scene(columns<float>("f4_", "<f4")));
    const LoadedScene f64 = load(scene(columns<double>("f8_", "<f8")));
    ASSERT_EQ(cones(f32).primitiveCount(), 3u);
    ASSERT_EQ(cones(f64).primitiveCount(), 3u);
    for (uint32_t i = 0; i < 3; ++i) {
        const Bounds3 a = cones(f32).bounds(i), b = cones(f64).bounds(i);
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(a.lo[k], b.lo[k]);
            EXPECT_EQ(a.hi[k], b.hi[k]);
        }
    }
    // Row 1's base is at x = 3 with radius 0.5: its bounds reach 2.5 … 3.5 (up to the bound's padding).
    EXPECT_NEAR(cones(f32).bounds(1).lo.x, 2.5f, 1e-4f);
    EXPECT_NEAR(cones(f32).bounds(1).hi.x, 3.5f, 1e-4f);
}

TEST(BulkSets, PerRowMaterialsIndexTheList) {
    const std::string index = npy("mi", "<i4", "(3,)", bytes(std::vector<int32_t>{1, 0, 1}));
    const LoadedScene s = load(scene(columns<float>("m_", "<f4"), R"("materials": ["a", "b"], "material_index": ")" + index + "\""));
    ASSERT_EQ(cones(s).primitiveCount(), 3u);
    const std::string bad = npy("mi_bad", "<i4", "(3,)", bytes(std::vector<int32_t>{1, 0, 2}));
    const std::string e = loadError(scene(columns<float>("m_", "<f4"), R"("materials": ["a", "b"], "material_index": ")" + bad + "\""));
    EXPECT_NE(e.find("row 2"), std::string::npos) << e;
    EXPECT_NE(e.find("0 to 1"), std::string::npos) << e;
}

// Each malformed column gets its own message: the key path, the file, what was found, what is wanted.
TEST(BulkSets, MalformedColumnsAreRefusedNamingFileAndProblem) {
    const Columns good = columns<float>("g_", "<f4");
    struct Case {
        const char* name;
        std::string baseFile;
        std::vector<std::string> wanted;
    };
    const std::vector<float> nine = {0, 0, 0, 3, 0, 0, 0, 0, 3};
    std::vector<float> withNan = nine;
    withNan[4] = std::nanf("");
    std::vector<float> withHuge = nine;
    withHuge[8] = 1e30f;
    const std::vector<Case> cases = {
        {"not npy", npy("magic", "<f4", "(3, 3)", bytes(nine), "False", "NUMPY!"), {"not a NumPy .npy file"}},
        {"truncated data", npy("short", "<f4", "(3, 3)", bytes(nine).substr(0, 30)), {"promises 36 bytes", "holds 30", "truncated"}},
        {"count that lies (too many bytes)", npy("long", "<f4", "(2, 3)", bytes(nine)), {"promises 24 bytes", "holds 36"}},
        {"string dtype", npy("str", "<U4", "(3, 3)", std::string(144, 'a')), {"dtype '<U4'", "not a float, integer or boolean"}},
        {"big-endian", npy("big", ">f4", "(3, 3)", bytes(nine)), {"big-endian"}},
        {"Fortran order", npy("fortran", "<f4", "(3, 3)", bytes(nine), "True"), {"Fortran order"}},
        {"wrong width", npy("wide", "<f4", "(3, 2)", bytes(nine).substr(0, 24)), {"/objects/0/base", "shape (3, 2)"}},
        {"fewer rows than the others", npy("rows", "<f4", "(2, 3)", bytes(nine).substr(0, 24)), {"3 rows, but base has 2"}},
        {"three dimensions", npy("dims", "<f4", "(3, 3, 1)", bytes(nine)), {"3 dimensions"}},
        // 2^32 * 2^31 elements fit a size_t, their 2^65 bytes wrap to 0 = the data held (fuzz_npy).
        {"byte count that wraps", npy("wraps", "<f4", "(4294967296, 2147483648)", ""), {"the shape overflows"}},
        {"NaN in a row", npy("nan", "<f4", "(3, 3)", bytes(withNan)), {"row 1", "not a finite"}},
        {"beyond the scene range", npy("huge", "<f4", "(3, 3)", bytes(withHuge)), {"row 2"}},
        {"a directory", folder().string(), {"/objects/0/base"}},
        {"missing", (folder() / "missing.npy").string(), {"missing.npy"}},
    };
    for (const Case& c : cases) {
        Columns bad = good;
        bad.base = c.baseFile;
        const std::string e = loadError(scene(bad));
        EXPECT_NE(e, "(no error)") << c.name;
        EXPECT_NE(e.find("/objects/0"), std::string::npos) << c.name << ": " << e;
        for (const std::string& w : c.wanted) EXPECT_NE(e.find(w), std::string::npos) << c.name << ": " << e;
    }
}

}  // namespace
}  // namespace penumbra
