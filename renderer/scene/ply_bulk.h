// The binary rows most PLY meshes are written as, read a block at a time instead of a value at
// a time (ply_reader.cpp picks them when the header's layout is exactly this, in the host's byte
// order): vertices of float x y z, or x y z nx ny nz (12 or 24 bytes a row), copied as they lie;
// triangles of a uchar count 3 and three int or uint indices (13 bytes a row), their indices
// copied 12 bytes at a time. Each checks everything it copies, as the general reader would:
// coordinates finite, normals long enough to normalise, counts 3, indices below `vertexCount`.
// On false the output is unspecified and the caller reads the rows again with the general
// reader, which names the row that is wrong; so both paths give one mesh and the same errors.
#pragma once

#include <cstddef>
#include <cstdint>

#include "math/vec3.h"

namespace penumbra {

// Whether the `count` floats at `bytes` (any alignment) are all finite.
bool finiteFloats(const unsigned char* bytes, size_t count);

// `normals` null: rows of x y z; else x y z nx ny nz.
bool copyFloatVertices(const unsigned char* rows, size_t count, Vec3* positions, Vec3* normals);

// `signedIndices`: int (a negative one is out of range), else uint.
bool copyTriangles(const unsigned char* rows, size_t count, bool signedIndices, uint64_t vertexCount, uint32_t* corners);

}  // namespace penumbra
