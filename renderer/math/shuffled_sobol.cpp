#include "math/shuffled_sobol.h"

#include "math/batch.h"
#include "math/sobol2d.h"

namespace penumbra {

// One body compiled three times, the version for the CPU picked when the program is loaded
// (math/batch.h): SSE4.1 has the 32-bit multiply as one instruction (pmulld), AVX2 takes the whole
// chunk at once. Integer arithmetic and an exact conversion, so every version gives the same bits.
PENUMBRA_TARGET_CLONES("avx2", "sse4.1", "default") void ShuffledSobol2D::points(uint32_t first, int count,
                                                                         float* __restrict u, float* __restrict v) const {
    const uint32_t seedX = uint32_t(scramble_), seedY = uint32_t(scramble_ >> 32);
    for (int i = 0; i < count; ++i) {
        const uint32_t index = owenShuffledIndex(first + uint32_t(i), shuffleSeed_);
        ScrambledSobol2D::pointOf(index, seedX, seedY, u[i], v[i]);
    }
}

}  // namespace penumbra
