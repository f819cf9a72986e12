// The PLY reader (scene/ply_reader.h): one mesh written in ASCII, binary little-endian and
// binary big-endian, with any coordinate and index types and with properties and elements to
// read past, is read as the same mesh, equal to the arrays it was written from and to the mesh
// the OBJ reader makes of its OBJ text; every malformed header or body — truncation, counts
// that lie, bad indices, non-finite numbers, bad list counts — is an Error that names where.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "scene/obj_reader.h"
#include "scene/ply_reader.h"
#include "support/ply_writer.h"

namespace penumbra {
namespace {

std::string plyError(const std::string& bytes) {
    try {
        parsePly(bytes, "m.ply");
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

// A tetrahedron-like solid with a quad, normals on request; coordinates that are exact in every type.
PlyMesh sample(bool normals) {
    PlyMesh m;
    m.positions = {{0, 0, 0}, {2, 0, 0}, {3, 1, 0}, {0, 1, 0}, {1, 1, 5}};
    if (normals) m.normals = {{0, 0, -1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, 0, 1}};
    m.faces = {{0, 1, 2, 3}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
    return m;
}

void expectSameMesh(const TriangleMesh& a, const TriangleMesh& b) {
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.normals, b.normals);
    EXPECT_EQ(a.indices, b.indices);
}

TEST(PlyReader, ReadsTheArraysItWasWrittenFrom) {
    const PlyMesh s = sample(true);
    const TriangleMesh m = parsePly(writePly(s), "m.ply");
    EXPECT_EQ(m.positions, s.positions);
    EXPECT_EQ(m.normals, s.normals);
    // The quad 0 1 2 3: 1–3 is the shorter diagonal.
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 3, 1, 2, 3, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4}));
}

TEST(PlyReader, AllFormatsAndTypesGiveTheSameMesh) {
    for (const bool normals : {false, true}) {
        const PlyMesh s = sample(normals);
        const TriangleMesh reference = parsePly(writePly(s), "m.ply");
        for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"})
            for (const char* coordinates : {"float", "double", "float32", "float64"})
                for (const bool extras : {false, true}) {
                    SCOPED_TRACE(std::string(format) + " " + coordinates + (extras ? " extras" : "") + (normals ? " normals" : ""));
                    PlyWriteOptions o;
                    o.format = format;
                    o.coordinateType = coordinates;
                    o.extras = extras;
                    expectSameMesh(parsePly(writePly(s, o), "m.ply"), reference);
                }
        // Integer positions (no normals: they would not be unit length) and every index type.
        for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"})
            for (const char* coordinates : {"char", "uchar", "short", "ushort", "int", "uint", "int8", "uint16"})
                for (const char* index : {"uchar", "char", "short", "ushort", "int", "uint", "int32", "uint8"})
                    for (const char* count : {"uchar", "int", "ushort"}) {
                        if (normals) continue;
                        SCOPED_TRACE(std::string(format) + " " + coordinates + " " + index + " " + count);
                        PlyWriteOptions o;
                        o.format = format;
                        o.coordinateType = coordinates;
                        o.indexType = index;
                        o.countType = count;
                        expectSameMesh(parsePly(writePly(s, o), "m.ply"), reference);
                    }
    }
}

// Each triangle corner's position and normal, in order: what rendering sees of a mesh.
std::vector<std::pair<Vec3, Vec3>> corners(const TriangleMesh& m) {
    std::vector<std::pair<Vec3, Vec3>> out;
    for (const uint32_t i : m.indices) out.emplace_back(m.positions[i], m.normals.empty() ? Vec3() : m.normals[i]);
    return out;
}

TEST(PlyReader, SameMeshAsTheObjReader) {
    for (const bool normals : {false, true}) {
        PlyMesh s = sample(normals);
        s.positions[2] = {0.1f, 1e-7f, -3.25e5f};  // not exact in decimal: both must round alike
        const TriangleMesh obj = parseObj(writeObj(s), "m.obj");
        for (const char* format : {"ascii", "binary_little_endian"}) {
            // The same triangles; OBJ numbers vertices by first use (0 1 3 2 4 here), PLY keeps the file's order.
            const TriangleMesh ply = parsePly(writePly(s, {format}), "m.ply");
            EXPECT_EQ(corners(ply), corners(obj));
            EXPECT_EQ(obj.positions[2], ply.positions[3]);
        }
        // Where first use is the file's order, the arrays are equal too.
        s.faces = {{0, 1, 2}, {0, 2, 3}, {1, 3, 4}};
        expectSameMesh(parsePly(writePly(s, {"ascii"}), "m.ply"), parseObj(writeObj(s), "m.obj"));
        expectSameMesh(parsePly(writePly(s), "m.ply"), parseObj(writeObj(s), "m.obj"));
    }
}

TEST(PlyReader, CrLfHeaderAndFacesBeforeVertices) {
    const TriangleMesh m = parsePly(
        "ply\r\nformat ascii 1.0\r\nelement face 1\r\nproperty list uchar uint vertex_index\r\nelement vertex 3\r\n"
        "property float x\r\nproperty float y\r\nproperty float z\r\nend_header\r\n3 0 1 2\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n",
        "m.ply");
    EXPECT_EQ(m.positions, (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2}));
}

const std::string kAsciiHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";

TEST(PlyReader, HeaderErrorsHaveLines) {
    EXPECT_EQ(plyError("plx\n"), "m.ply:1:1: not a PLY file (it does not start with a line \"ply\")");
    EXPECT_EQ(plyError("ply\nformat binary_middle_endian 1.0\nend_header\n"),
              "m.ply:2:8: unknown format \"binary_middle_endian\" (formats: ascii, binary_little_endian, binary_big_endian)");
    EXPECT_EQ(plyError("ply\nformat ascii 2.0\nend_header\n"), "m.ply:2:14: PLY version 2.0 (1.0 is read)");
    EXPECT_EQ(plyError("ply\nformat ascii 1.0\nproperty float x\nend_header\n"), "m.ply:3:1: a property before any element");
    EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement vertex 3\nproperty int64 x\nend_header\n"),
              "m.ply:4:10: unknown property type \"int64\" (types: char uchar short ushort int uint float double, or int8 … float64)");
    EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement vertex -3\nend_header\n"),
              "m.ply:3:16: the element count \"-3\" is not a non-negative integer");
    EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement vertex 3\nproperty list float int x\nend_header\n"),
              "m.ply:4:15: a list's count type must be an integer type");
    EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement vertex 3\n"), "m.ply:4:1: the file ends inside the header (no \"end_header\" line)");
    EXPECT_EQ(plyError("ply\nformat ascii 1.0\nbogus\nend_header\n"),
              "m.ply:3:1: unknown header line \"bogus\" (header lines: format, element, property, comment, obj_info, end_header)");
    EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n"),
              "m.ply: the header has no element \"vertex\"");
    EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nend_header\n"),
              "m.ply: the header has no element \"face\" (a mesh needs faces)");
    EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nelement face 0\nend_header\n"),
              "m.ply:3:1: element \"vertex\" has no property \"z\"");
    EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\n"
                       "element face 0\nproperty list uchar int vertex_indices\nend_header\n"),
              "m.ply:3:1: element \"vertex\" has some of nx, ny, nz but not all three");
    EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
                       "element face 0\nproperty list uchar float vertex_indices\nend_header\n"),
              "m.ply:8:1: \"vertex_indices\" must be a list of integers (property list uchar int vertex_indices)");
    EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
                       "element face 0\nproperty int vertex_indices\nend_header\n"),
              "m.ply:8:1: \"vertex_indices\" must be a list of integers (property list uchar int vertex_indices)");
    EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty double x\nend_header\n"),
              "m.ply:5:1: a second property \"x\" in element \"vertex\"");
    EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement vertex 0\nelement vertex 0\nend_header\n"), "m.ply:4:9: a second element \"vertex\"");
}

TEST(PlyReader, AsciiBodyErrorsNameTheRow) {
    EXPECT_EQ(plyError(kAsciiHeader + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"), "m.ply:11:3: vertex 1: y: \"nan\" is not a finite number");
    EXPECT_EQ(plyError(kAsciiHeader + "0 0 0\n1 0 0\n0 1 zero\n3 0 1 2\n"), "m.ply:12:5: vertex 2: z: expected a number, got \"zero\"");
    EXPECT_EQ(plyError(kAsciiHeader + "0 0 0\n1 0 0\n0 1e40 0\n3 0 1 2\n"), "m.ply:12:3: vertex 2: y: \"1e40\" is outside the range of a float");
    EXPECT_EQ(plyError(kAsciiHeader + "0 0 0\n1 0\n0 1 0\n3 0 1 2\n"), "m.ply:11:4: vertex 1: the line ends before z");
    EXPECT_EQ(plyError(kAsciiHeader + "0 0 0 7\n1 0 0\n0 1 0\n3 0 1 2\n"),
              "m.ply:10:7: vertex 0: more values on the line than the element has properties: \"7\"");
    EXPECT_EQ(plyError(kAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"), "m.ply:13:7: face 0: vertex index 3 is out of range (the file has 3 vertices)");
    EXPECT_EQ(plyError(kAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n"), "m.ply:13:7: face 0: vertex index -1 is out of range (the file has 3 vertices)");
    EXPECT_EQ(plyError(kAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n"), "m.ply:13:1: face 0: a face needs at least 3 corners, found 2");
    EXPECT_EQ(plyError(kAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n300 0 1 2\n"),
              "m.ply:13:1: face 0: vertex_indices: 300 is outside the range of uchar");
    EXPECT_EQ(plyError(kAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2.5\n"), "m.ply:13:7: face 0: vertex_indices: expected an integer, got \"2.5\"");
    EXPECT_EQ(plyError(kAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n"),
              "m.ply:14:1: \"3\" follows the last element (the header's counts are smaller than the data?)");
    // Counts larger than the data: caught before the rows are read where the rows cannot fit,
    // else at the first row missing.
    EXPECT_EQ(plyError(kAsciiHeader + "0 0 0\n1 0 0\n"),
              "m.ply:10:1: element \"vertex\": 3 rows of 3 values do not fit in the 12 bytes left (the file is truncated, or the count is wrong)");
    EXPECT_EQ(plyError(kAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n"),
              "m.ply:13:1: face 0: the file ends before this row; the header promises 1 (the file is truncated, or the count is too large)");
}

// A binary little-endian body of the sample mesh (no normals), cut or edited by the tests.
std::string binarySample() { return writePly(sample(false)); }
size_t bodyStart(const std::string& ply) { return ply.find("end_header\n") + 11; }

TEST(PlyReader, BinaryBodyErrorsNameTheRowAndByte) {
    const std::string ply = binarySample();
    const size_t body = bodyStart(ply);
    const std::string lastFace = std::to_string(ply.size() - 13);
    // Truncated in the faces: named before any read past the end.
    EXPECT_EQ(plyError(ply.substr(0, ply.size() - 5)),
              "m.ply: face 4 (byte " + lastFace + "): vertex_indices: a list of 3 int runs past the end of the file (truncated, or a wrong count)");
    EXPECT_EQ(plyError(ply.substr(0, ply.size() - 13)),
              "m.ply: face 4 (byte " + lastFace + "): the file ends inside vertex_indices (truncated, or a count is too large)");
    // Truncated in the vertices: the element does not fit.
    EXPECT_EQ(plyError(ply.substr(0, body + 50)), "m.ply: element \"vertex\": 5 rows of at least 12 bytes do not fit in the 50 bytes left at byte " +
                                                      std::to_string(body) + " (the file is truncated, or the count is wrong)");
    // Counts that lie: larger than the data (here the faces' bytes are read as vertices, and what
    // is left as faces), smaller than the data.
    std::string more = ply;
    more.replace(more.find("element vertex 5"), 16, "element vertex 9");
    EXPECT_EQ(plyError(more), "m.ply: face 0 (byte " + std::to_string(body + 9 * 12) + "): vertex index 67108864 is out of range (the file has 9 vertices)");
    std::string huge = ply;
    huge.replace(huge.find("element face 5"), 14, "element face 99999999999999");
    EXPECT_EQ(plyError(huge).find("m.ply: element \"face\": 99999999999999 rows of at least 1 bytes do not fit"), 0u) << plyError(huge);
    std::string fewer = ply;
    fewer.replace(fewer.find("element face 5"), 14, "element face 4");
    EXPECT_EQ(plyError(fewer), "m.ply: 13 bytes follow the last element at byte " + lastFace + " (the header's counts are smaller than the data?)");
}

// `ply` with the bytes at body offset `at` replaced by `bytes`.
std::string patched(std::string ply, size_t at, const void* bytes, size_t n) {
    std::memcpy(&ply[bodyStart(ply) + at], bytes, n);
    return ply;
}
// "(byte N)" of the row at body offset `at`.
std::string byte(const std::string& ply, size_t at) { return "(byte " + std::to_string(bodyStart(ply) + at) + ")"; }

TEST(PlyReader, BinaryValuesAreChecked) {
    const std::string ply = binarySample();
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    EXPECT_EQ(plyError(patched(ply, 12 + 4, &nan, 4)), "m.ply: vertex 1 " + byte(ply, 12) + ": y is NaN");
    EXPECT_EQ(plyError(patched(ply, 24 + 8, &inf, 4)), "m.ply: vertex 2 " + byte(ply, 24) + ": z is infinite");
    const size_t faces = 5 * 12;
    const int32_t bad = 5, negative = -2;
    EXPECT_EQ(plyError(patched(ply, faces + 1 + 4, &bad, 4)), "m.ply: face 0 " + byte(ply, faces) + ": vertex index 5 is out of range (the file has 5 vertices)");
    EXPECT_EQ(plyError(patched(ply, faces + 1, &negative, 4)), "m.ply: face 0 " + byte(ply, faces) + ": vertex index -2 is out of range (the file has 5 vertices)");
    const uint8_t two = 2, many = 250;
    EXPECT_EQ(plyError(patched(ply, faces, &two, 1)), "m.ply: face 0 " + byte(ply, faces) + ": a face needs at least 3 corners, found 2");
    EXPECT_EQ(plyError(patched(ply, faces, &many, 1)),
              "m.ply: face 0 " + byte(ply, faces) + ": vertex_indices: a list of 250 int runs past the end of the file (truncated, or a wrong count)");

    // A double coordinate beyond the float range; negative and huge list counts of wider types.
    PlyWriteOptions o;
    o.coordinateType = "double";
    PlyMesh s = sample(false);
    const std::string doubles = writePly(s, o);
    const double big = 1e300;
    EXPECT_EQ(plyError(patched(doubles, 0, &big, 8)), "m.ply: vertex 0 " + byte(doubles, 0) + ": x = 1e+300 is outside the range of a float");
    o = {};
    o.countType = "int";
    const std::string intCounts = writePly(s, o);
    const int32_t minusOne = -1, hugeCount = 2000000000;
    EXPECT_EQ(plyError(patched(intCounts, faces, &minusOne, 4)), "m.ply: face 0 " + byte(intCounts, faces) + ": vertex_indices: the list's count is -1");
    EXPECT_EQ(plyError(patched(intCounts, faces, &hugeCount, 4)),
              "m.ply: face 0 " + byte(intCounts, faces) + ": vertex_indices: a list of 2000000000 int runs past the end of the file (truncated, or a wrong count)");
    o.countType = "uint";
    const uint32_t maxCount = 0xFFFFFFFFu;
    EXPECT_NE(plyError(patched(writePly(s, o), faces, &maxCount, 4)).find("a list of 4294967295 int runs past the end"), std::string::npos);
}

// The usual binary layout (float x y z with or without nx ny nz, uchar-counted int or uint
// triangles, the host's byte order) is copied a block at a time (scene/ply_bulk.h): it must give
// the mesh the general reader gives of the same mesh in ASCII, and for each wrong value the
// general reader's message, naming the row and its byte.
TEST(PlyReader, BulkRowsReadAsTheGeneralReader) {
    const char* host = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ ? "binary_little_endian" : "binary_big_endian";
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    for (const bool normals : {false, true})
        for (const char* index : {"int", "uint"}) {
            SCOPED_TRACE(std::string(index) + (normals ? " normals" : ""));
            PlyWriteOptions o;
            o.format = host;
            o.indexType = index;
            PlyWriteOptions ascii = o;
            ascii.format = "ascii";
            PlyMesh s = sample(normals);
            s.faces = {{0, 1, 2}, {0, 2, 3}, {1, 3, 4}, {2, 3, 4}};
            expectSameMesh(parsePly(writePly(s, o), "m.ply"), parsePly(writePly(s, ascii), "m.ply"));
            const size_t row = normals ? 24 : 12, faces = 5 * row;
            const std::string ply = writePly(s, o);
            // The last row of each element, so that the rows before it were copied.
            EXPECT_EQ(plyError(patched(ply, 4 * row + 4, &nan, 4)), "m.ply: vertex 4 " + byte(ply, 4 * row) + ": y is NaN");
            EXPECT_EQ(plyError(patched(ply, 4 * row, &inf, 4)), "m.ply: vertex 4 " + byte(ply, 4 * row) + ": x is infinite");
            const int32_t five = 5, negative = -1;
            EXPECT_EQ(plyError(patched(ply, faces + 3 * 13 + 1 + 8, &five, 4)),
                      "m.ply: face 3 " + byte(ply, faces + 3 * 13) + ": vertex index 5 is out of range (the file has 5 vertices)");
            EXPECT_EQ(plyError(patched(ply, faces + 3 * 13 + 1, &negative, 4)),
                      std::string("m.ply: face 3 ") + byte(ply, faces + 3 * 13) + ": vertex index " +
                          (std::string(index) == "int" ? "-1" : "4294967295") + " is out of range (the file has 5 vertices)");
            const uint8_t two = 2;
            EXPECT_EQ(plyError(patched(ply, faces + 3 * 13, &two, 1)),
                      "m.ply: face 3 " + byte(ply, faces + 3 * 13) + ": a face needs at least 3 corners, found 2");
            EXPECT_EQ(plyError(ply.substr(0, ply.size() - 5)),
                      "m.ply: face 3 " + byte(ply, faces + 3 * 13) + ": vertex_indices: a list of 3 " + index +
                          " runs past the end of the file (truncated, or a wrong count)");
            if (normals) {
                const float zero[3] = {0, 0, 0};
                EXPECT_EQ(plyError(patched(ply, 4 * row + 12, zero, 12)),
                          "m.ply: vertex 4 " + byte(ply, 4 * row) + ": the normal is zero (or too short to normalise)");
                EXPECT_EQ(plyError(patched(ply, 4 * row + 20, &nan, 4)), "m.ply: vertex 4 " + byte(ply, 4 * row) + ": nz is NaN");
            }
            // A polygon in the last row: the rows are read one by one instead, to the same mesh.
            s.faces.back() = {2, 3, 0, 4};
            expectSameMesh(parsePly(writePly(s, o), "m.ply"), parsePly(writePly(s, ascii), "m.ply"));
        }
}

TEST(PlyReader, ZeroNormalsAndNoFaces) {
    PlyMesh s = sample(true);
    s.normals[3] = {0, 0, 0};
    EXPECT_EQ(plyError(writePly(s)), "m.ply: vertex 3 " + byte(writePly(s), 72) + ": the normal is zero (or too short to normalise)");
    s = sample(false);
    s.faces.clear();
    EXPECT_EQ(plyError(writePly(s)), "m.ply: the file has no faces (element \"face\" has no rows)");
}

}  // namespace
}  // namespace penumbra
