// Mesh files through loadMesh and the "mesh" object: the format is chosen by content, not by
// name; paths that are not regular files (a directory, a FIFO, a device, a symlink loop) are
// refused by name without blocking; binary PLY rows of float x y z that lie aligned are read in
// place; a placement that pushes vertices out of range is an error at the transform's key path.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "geometry/triangle_mesh.h"
#include "scene/loader.h"
#include "scene/mesh_reader.h"
#include "scene/ply_reader.h"
#include "support/ply_writer.h"

namespace penumbra {
namespace {

namespace fs = std::filesystem;

class MeshFile : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("penumbra_mesh_file_test_" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string write(const std::string& name, const std::string& bytes) const {
        std::ofstream(dir_ / name, std::ios::binary) << bytes;
        return (dir_ / name).string();
    }
    static std::string loadError(const std::string& path) {
        try {
            loadMesh(path);
        } catch (const Error& e) {
            return e.what();
        }
        return "(no error)";
    }
    std::string sceneError(const std::string& object) const {
        try {
            loadSceneFromText(R"({"objects": [)" + object + "]}", "s.json", dir_.string());
        } catch (const Error& e) {
            return e.what();
        }
        return "(no error)";
    }

    fs::path dir_;
};

PlyMesh triangle() {
    PlyMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.faces = {{0, 1, 2}};
    return m;
}

TEST_F(MeshFile, FormatIsChosenByContent) {
    const TriangleMesh fromPly = loadMesh(write("ply_named.obj", writePly(triangle())));
    const TriangleMesh fromObj = loadMesh(write("obj_named.ply", writeObj(triangle())));
    EXPECT_EQ(fromPly.positions, fromObj.positions);
    EXPECT_EQ(fromPly.indices, fromObj.indices);
    EXPECT_EQ(loadError(write("crlf.ply", "ply\r\nformat ascii 1.0\r\n")), write("crlf.ply", "ply\r\nformat ascii 1.0\r\n") +
                                                                            ":3:1: the file ends inside the header (no \"end_header\" line)");
}

TEST_F(MeshFile, PathsThatAreNotFilesAreRefusedWithoutBlocking) {
    const std::string missing = (dir_ / "missing.ply").string();
    EXPECT_EQ(loadError(missing), missing + ": cannot open the mesh: no such file");
    EXPECT_EQ(loadError(dir_.string()), dir_.string() + ": the mesh is a directory, not a file");
    const std::string fifo = (dir_ / "fifo").string();
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_EQ(loadError(fifo), fifo + ": the mesh is a FIFO (named pipe), not a file");
    EXPECT_EQ(loadError("/dev/zero"), "/dev/zero: the mesh is a character device, not a file");
    fs::create_symlink(dir_ / "b", dir_ / "a");
    fs::create_symlink(dir_ / "a", dir_ / "b");
    const std::string loop = (dir_ / "a").string();
    EXPECT_EQ(loadError(loop), loop + ": cannot open the mesh: too many levels of symbolic links (a symlink loop?)");
    EXPECT_EQ(loadError(write("empty.obj", "")), write("empty.obj", "") + ": the file has no faces (no \"f\" statement)");
}

TEST_F(MeshFile, AlignedFloatRowsOfBinaryPlyAreReadInPlace) {
    // The same file with its header 0–3 bytes longer: exactly one of the four puts the rows of
    // float x y z 4-byte aligned in the mapping, where the positions view them (no copy); the
    // others are copied. All give the parser's mesh of the same bytes, and Embree's 16-byte load
    // of the last vertex stays inside the file (vertexCapacity) either way.
    const std::string bytes = writePly(triangle());
    const size_t comment = bytes.find("comment ") + 8;
    int views = 0;
    for (int pad = 0; pad < 4; ++pad) {
        std::string padded = bytes;
        padded.insert(comment, std::string(size_t(pad), '-'));
        const size_t body = padded.find("end_header\n") + 11;
        const std::string path = write("pad" + std::to_string(pad) + ".ply", padded);
        const TriangleMesh loaded = loadMesh(path);
        EXPECT_EQ(loaded.positions.isView(), body % 4 == 0) << pad;
        views += loaded.positions.isView();
        const TriangleMesh parsed = parsePly(padded, "m.ply");
        EXPECT_FALSE(parsed.positions.isView());
        EXPECT_EQ(loaded.positions, parsed.positions) << pad;
        EXPECT_EQ(loaded.indices, parsed.indices) << pad;
        EXPECT_GT(loaded.buffers().vertexCapacity, loaded.buffers().vertexCount) << pad;
        // A "mesh" object keeps the view when nothing places it, and copies what a transform moves.
        const std::string object = R"({"type": "mesh", "file": ")" + path + R"(")";
        for (const bool placed : {false, true}) {
            const LoadedScene s = loadSceneFromText(
                R"({"objects": [)" + object + (placed ? R"(, "transform": {"translate": [0, 0, 5]}})" : "}") + "]}", "s.json",
                dir_.string());
            const auto& m = dynamic_cast<const TriangleMesh&>(*s.scene.geometries[0]);
            EXPECT_EQ(m.positions.isView(), !placed && body % 4 == 0) << pad;
            EXPECT_EQ(m.positions[1], placed ? Vec3(1, 0, 5) : Vec3(1, 0, 0)) << pad;
        }
    }
    EXPECT_EQ(views, 1);
}

TEST_F(MeshFile, MeshObjectReadsPlyAndNamesTheFileKeyOnErrors) {
    write("t.ply", writePly(triangle()));
    const LoadedScene s = loadSceneFromText(R"({"objects": [{"type": "mesh", "file": "t.ply", "transform": {"scale": 2}}]})", "s.json",
                                            dir_.string());
    ASSERT_EQ(s.scene.geometries.size(), 1u);
    const auto& m = dynamic_cast<const TriangleMesh&>(*s.scene.geometries[0]);
    EXPECT_EQ(m.positions[1], Vec3(2, 0, 0));
    write("bad.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_EQ(sceneError(R"({"type": "mesh", "file": "bad.obj"})"),
              "s.json:1:39: /objects/0/file: " + (dir_ / "bad.obj").string() + ":2:5: \"nan\" is not a finite number");
    EXPECT_EQ(sceneError(R"({"type": "mesh", "file": "."})"),
              "s.json:1:39: /objects/0/file: " + (dir_ / ".").string() + ": the mesh is a directory, not a file");
}

TEST_F(MeshFile, PlacementOutOfRangeIsAnErrorAtTheTransform) {
    write("t.obj", writeObj(triangle()));
    // 3e38 is a float, but the placed vertex (3e38, 0, 0) is past the ±1e18 products of edges need.
    EXPECT_EQ(sceneError(R"({"type": "mesh", "file": "t.obj", "transform": {"scale": 3e38}})"),
              "s.json:1:61: /objects/0/transform: vertex 1 must lie within ±1e+18 of the origin, got (3e+38, 0, 0) after the transform");
    EXPECT_EQ(sceneError(R"({"type": "mesh", "file": "t.obj", "transform": {"translate": [0, 2e18, 0]}})"),
              "s.json:1:61: /objects/0/transform: vertex 0 must lie within ±1e+18 of the origin, got (0, 2e+18, 0) after the transform");
    write("far.obj", "v 0 0 0\nv 1e30 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_EQ(sceneError(R"({"type": "mesh", "file": "far.obj"})"),
              "s.json:1:39: /objects/0/file: vertex 1 must lie within ±1e+18 of the origin, got (1e+30, 0, 0)");
}

}  // namespace
}  // namespace penumbra
