#include "math/sobol2d.h"

namespace penumbra {

// One body compiled twice, the version for the CPU picked when the program is loaded (GCC's and
// Clang's target_clones): each of the scramble's 32-bit multiplies is one instruction under
// SSE4.1 (pmulld), five under SSE2. (AVX2's 8 lanes cost more for the usual 4 points of a stream:
// callgrind.) Integer arithmetic, and a conversion of integers below 2²⁴ (exact): both versions
// give the same bits.
[[gnu::target_clones("sse4.1", "default")]] void ScrambledSobol2D::points(uint32_t first, int count, float* u,
                                                                       float* v) const {
    for (int i = 0; i < count; ++i) pointOf(scramble_, first + uint32_t(i), u[i], v[i]);
}

}  // namespace penumbra
