// Test support: PLY files written from a mesh given as arrays (independently of the reader), in
// any of the three formats, with the coordinate and index types chosen, and optionally with
// properties and elements a mesh reader must read past (a colour and a list in the vertex rows,
// a flag before the corners, an "edge" element and a list-only "material" element between the
// vertices and the faces).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "math/vec3.h"

namespace penumbra {

struct PlyMesh {
    std::vector<Vec3> positions, normals;       // normals empty or one per position
    std::vector<std::vector<int64_t>> faces;    // corner indices (any values: tests write bad ones too)
};

struct PlyWriteOptions {
    std::string format = "binary_little_endian";  // or ascii, binary_big_endian
    std::string coordinateType = "float";          // the type of x, y, z (and nx, ny, nz)
    std::string countType = "uchar", indexType = "int";
    bool extras = false;
};

std::string writePly(const PlyMesh& mesh, const PlyWriteOptions& options = {});

// The same mesh as OBJ text (v, vn, f with v//vn corners when there are normals); numbers as
// "%.9g", which a correctly rounded reader turns back into the same floats.
std::string writeObj(const PlyMesh& mesh);

}  // namespace penumbra
