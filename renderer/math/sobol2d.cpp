#include "math/sobol2d.h"

namespace penumbra {

// One body compiled twice, the version for the CPU picked when the program is loaded (GCC's and
// Clang's target_clones): each of the scramble's 32-bit multiplies is one instruction under
// SSE4.1 (pmulld), five under SSE2. (AVX2's 8 lanes cost more for the usual 4 points of a stream:
// callgrind.) Integer arithmetic, and a conversion of integers below 2²⁴ (exact): both versions
// give the same bits.
[[gnu::target_clones("sse4.1", "default")]] void ScrambledSobol2D::points(uint32_t first, int count, float* u,
                                                                       float* v) const {
    const uint32_t seedX = uint32_t(scramble_), seedY = uint32_t(scramble_ >> 32);
    for (int i = 0; i < count; ++i) {
        const uint32_t index = first + uint32_t(i);
        // Below 2²⁴, so the signed conversion (which SSE2 has) is exact.
        u[i] = float(int32_t(reverseBits32(laineKarras(index, seedX)) >> 8)) * 0x1p-24f;
        v[i] = float(int32_t(reverseBits32(laineKarras(sobolSecondReversed(index), seedY)) >> 8)) * 0x1p-24f;
    }
}

}  // namespace penumbra
