#include "math/sobol2d.h"

namespace penumbra {

// One body compiled three times, the version for the CPU picked when the program is loaded
// (GCC's target_clones, math/batch.h): each of the scramble's 32-bit multiplies is one instruction
// under SSE4.1 (pmulld), five under SSE2; AVX2 takes 8 lanes at once, which pays for a batch of
// both streams' points (8 at the default 8 shadow rays: callgrind). No "fma" among the targets:
// the arithmetic is integer, and a conversion of integers below 2²⁴ (exact), so every version
// gives the same bits.
PENUMBRA_TARGET_CLONES("avx2", "sse4.1", "default") void SobolLanes::points(int count, float* __restrict u,
                                                                     float* __restrict v) const {
    for (int i = 0; i < count; ++i) ScrambledSobol2D::pointOf(index[i], seedX[i], seedY[i], u[i], v[i]);
}

}  // namespace penumbra
