// The OBJ reader (scene/obj_reader.h): known files give exactly the vertices, normals and
// triangles they describe (index forms, negative indices, polygons, vertex deduplication in
// order of first use, ignored statements), and every malformed input is an Error with the
// file, line and column of the fault and what is wrong.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "scene/obj_reader.h"

namespace penumbra {
namespace {

std::string objError(const std::string& text) {
    try {
        parseObj(text, "m.obj");
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(ObjReader, ReadsPositionsAndTrianglesExactly) {
    const TriangleMesh m = parseObj(
        "# a comment\n"
        "o thing\ng group\ns 1\nmtllib x.mtl\nusemtl red\n"
        "v 0 0 0\n"
        "v 1.5 -2e-3 0.1\n"
        "\tv   0.25  1e2 -0  # trailing comment\r\n"
        "vt 0.5 0.5\n"
        "l 1 2\np 1\n"
        "f 1 2 3\n",
        "m.obj");
    ASSERT_EQ(m.positions.size(), 3u);
    EXPECT_EQ(m.positions[0], Vec3(0, 0, 0));
    EXPECT_EQ(m.positions[1], Vec3(1.5f, -2e-3f, 0.1f));  // correctly rounded, as the compiler rounds literals
    EXPECT_EQ(m.positions[2], Vec3(0.25f, 100, 0));
    EXPECT_TRUE(m.normals.empty());
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2}));
}

TEST(ObjReader, IndexFormsAndNegativeIndices) {
    const TriangleMesh m = parseObj(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvn 0 0 1\n"
        "f 1/1/1 2/2/1 3/1/1\n"
        "f -3//-1 -2//1 -1/-1/1\n",
        "m.obj");
    // Both faces are the same corners with the same normal: one vertex per position.
    ASSERT_EQ(m.positions.size(), 3u);
    ASSERT_EQ(m.normals.size(), 3u);
    EXPECT_EQ(m.normals[1], Vec3(0, 0, 1));
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 1, 2}));
}

TEST(ObjReader, EachPositionNormalPairIsOneVertexInOrderOfFirstUse) {
    const TriangleMesh m = parseObj(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nvn 0 0 -1\n"
        "f 4//1 2//1 3//1\n"
        "f 2//2 4//2 3//1\n",
        "m.obj");
    // Vertices in order of first use: (4,1) (2,1) (3,1) (2,2) (4,2).
    ASSERT_EQ(m.positions.size(), 5u);
    EXPECT_EQ(m.positions[0], Vec3(1, 1, 0));
    EXPECT_EQ(m.positions[3], Vec3(1, 0, 0));
    EXPECT_EQ(m.normals[3], Vec3(0, 0, -1));
    EXPECT_EQ(m.normals[2], Vec3(0, 0, 1));
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 2}));
}

TEST(ObjReader, NormalsDroppedUnlessEveryCornerHasOne) {
    const TriangleMesh m = parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nvn 1 0 0\nf 1//1 2//1 3//1\nf 2//2 4 3\n", "m.obj");
    EXPECT_TRUE(m.normals.empty());
    ASSERT_EQ(m.positions.size(), 4u);  // (2,1) and (2,2) became one vertex
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2}));
}

TEST(ObjReader, QuadsSplitAlongTheShorterDiagonalLargerPolygonsFan) {
    // Corners 1–3 closer than 0–2: split along 1–3.
    const TriangleMesh a = parseObj("v 0 0 0\nv 2 0 0\nv 3 1 0\nv 0 1 0\nf 1 2 3 4\n", "m.obj");
    EXPECT_EQ(a.indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2}));  // triangles (0,1,3) (1,2,3); vertices by first use
    EXPECT_EQ(a.positions[2], Vec3(0, 1, 0));
    // 0–2 shorter: split along 0–2.
    const TriangleMesh b = parseObj("v 0 0 0\nv 3 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", "m.obj");
    EXPECT_EQ(b.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    // A square (a tie) splits along 1–3.
    const TriangleMesh s = parseObj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", "m.obj");
    EXPECT_EQ(s.indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2}));
    const TriangleMesh p = parseObj("v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\n", "m.obj");
    EXPECT_EQ(p.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
}

TEST(ObjReader, VertexColoursAndWAreReadPast) {
    const TriangleMesh m = parseObj("v 0 0 0 1\nv 1 0 0 0.5 0.5 0.5\nv 0 1 0\nf 1 2 3\n", "m.obj");
    EXPECT_EQ(m.positions[1], Vec3(1, 0, 0));
}

TEST(ObjReader, MalformedNumbersArePositioned) {
    EXPECT_EQ(objError("v 0 0 0\nv 1 nan 0\n"), "m.obj:2:5: \"nan\" is not a finite number");
    EXPECT_EQ(objError("v inf 0 0\n"), "m.obj:1:3: \"inf\" is not a finite number");
    EXPECT_EQ(objError("v -INFINITY 0 0\n"), "m.obj:1:3: \"-INFINITY\" is not a finite number");
    EXPECT_EQ(objError("v 0 0 abc\n"), "m.obj:1:7: expected a number, got \"abc\"");
    EXPECT_EQ(objError("v 0 0 1.5x\n"), "m.obj:1:7: expected a number, got \"1.5x\"");
    EXPECT_EQ(objError("v 0 0 1,5\n"), "m.obj:1:7: expected a number, got \"1,5\"");
    EXPECT_EQ(objError("v +1 0 0\n"), "m.obj:1:3: expected a number, got \"+1\"");
    EXPECT_EQ(objError("v 0 1e39 0\n"), "m.obj:1:5: \"1e39\" is outside the range of a float");
    EXPECT_EQ(objError("v 0 -3.5e38 0\n"), "m.obj:1:5: \"-3.5e38\" is outside the range of a float");
    EXPECT_EQ(objError("v 0 0\n"), "m.obj:1:1: a vertex has 3 coordinates, optionally followed by w or by a colour r g b; found 2 numbers");
    EXPECT_EQ(objError("v 1 2 3 4 5 6 7\n"), "m.obj:1:15: more than 6 numbers in a vertex");
    EXPECT_EQ(objError("vn 0 0\n"), "m.obj:1:1: a normal has 3 coordinates; found 2");
    EXPECT_EQ(objError("vn 0 0 0\n"), "m.obj:1:1: the normal is zero (or too short to normalise)");
    // Columns count characters, not bytes.
    EXPECT_EQ(objError("# é\nv 0 0 é\n"), "m.obj:2:7: expected a number, got \"é\"");
}

TEST(ObjReader, BadIndicesArePositioned) {
    const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    EXPECT_EQ(objError(v + "f 1 2 4\n"), "m.obj:4:7: vertex index 4 is out of range: 3 vertices are defined before this line");
    EXPECT_EQ(objError(v + "f -4 2 3\n"), "m.obj:4:3: vertex index -4 is out of range: 3 vertices are defined before this line");
    EXPECT_EQ(objError(v + "f 0 1 2\n"), "m.obj:4:3: vertex index 0: OBJ indices start at 1 (or count back from -1)");
    EXPECT_EQ(objError(v + "f 1 2 99999999999999999999\n"),
              "m.obj:4:7: vertex index 99999999999999999999 is out of range: 3 vertices are defined before this line");
    EXPECT_EQ(objError("f 1 2 3\n" + v), "m.obj:1:3: vertex index 1 is out of range: 0 vertices are defined before this line");
    EXPECT_EQ(objError(v + "f 1//1 2//1 3//1\n"), "m.obj:4:6: normal index 1 is out of range: 0 normals are defined before this line");
    EXPECT_EQ(objError(v + "f 1/1 2/1 3/1\n"),
              "m.obj:4:5: texture coordinate index 1 is out of range: 0 texture coordinates are defined before this line");
    EXPECT_EQ(objError(v + "f 1 2 x\n"), "m.obj:4:7: expected a vertex index, got \"x\"");
    EXPECT_EQ(objError(v + "f 1 2 3/\n"), "m.obj:4:9: expected a texture coordinate index, got nothing");
    EXPECT_EQ(objError(v + "vn 0 0 1\nf 1 2 3//1/1\n"), "m.obj:5:7: malformed face corner \"3//1/1\" (its forms are v, v/vt, v//vn and v/vt/vn)");
    EXPECT_EQ(objError(v + "f 1 2\n"), "m.obj:4:1: a face needs at least 3 corners, found 2");
}

TEST(ObjReader, StatementsAndEmptyFiles) {
    EXPECT_EQ(objError("v 0 0 0\n  curv 0 1 1 2\n"),
              "m.obj:2:3: unknown statement \"curv\" (read: v, vn, f; ignored: o, g, s, usemtl, mtllib, vt, vp, l, p, comments)");
    EXPECT_EQ(objError("v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "m.obj: the file has no faces (no \"f\" statement)");
    EXPECT_EQ(objError(""), "m.obj: the file has no faces (no \"f\" statement)");
    EXPECT_EQ(objError(std::string("v 0 0 0\n\0\n", 10)).substr(0, 25), "m.obj:2:1: unknown statem");
}

}  // namespace
}  // namespace penumbra
