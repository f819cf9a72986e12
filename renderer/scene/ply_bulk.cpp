#include "scene/ply_bulk.h"

#include <cstring>
#include <limits>

namespace penumbra {

namespace {

// Whether the float with these bits is neither infinite nor NaN (an exponent of all ones).
inline bool finiteBits(uint32_t bits) { return (bits & 0x7F800000u) != 0x7F800000u; }

}  // namespace

bool finiteFloats(const unsigned char* bytes, size_t count) {
    // One pass over the bits, without a branch per value.
    bool finite = true;
    for (size_t i = 0; i < count; ++i) {
        uint32_t bits;
        std::memcpy(&bits, bytes + 4 * i, 4);
        finite &= finiteBits(bits);
    }
    return finite;
}

bool copyFloatVertices(const unsigned char* rows, size_t count, Vec3* positions, Vec3* normals) {
    static_assert(sizeof(Vec3) == 12, "a row's three floats are one Vec3");
    if (!normals) {
        std::memcpy(positions, rows, count * sizeof(Vec3));
        return finiteFloats(reinterpret_cast<const unsigned char*>(positions), 3 * count);
    }
    bool ok = true;
    for (size_t i = 0; i < count; ++i, rows += 24) {
        uint32_t bits[6];
        std::memcpy(bits, rows, 24);
        for (const uint32_t b : bits) ok &= finiteBits(b);
        std::memcpy(&positions[i], rows, 12);
        std::memcpy(&normals[i], rows + 12, 12);
        // As the general reader: shading normalises it in float, so its squared length must be a normal float.
        ok &= lengthSquared(normals[i]) >= std::numeric_limits<float>::min();
    }
    return ok;
}

bool copyTriangles(const unsigned char* rows, size_t count, bool signedIndices, uint64_t vertexCount, uint32_t* corners) {
    // A negative int reads as 2^31 or more: out of range when the limit is below that.
    const uint64_t limit = signedIndices && vertexCount > (uint64_t(1) << 31) ? uint64_t(1) << 31 : vertexCount;
    bool ok = true;
    for (size_t i = 0; i < count; ++i, rows += 13, corners += 3) {
        std::memcpy(corners, rows + 1, 12);
        ok &= (rows[0] == 3) & (corners[0] < limit) & (corners[1] < limit) & (corners[2] < limit);
    }
    return ok;
}

}  // namespace penumbra
