#include "math/sobol2d.h"

#include <initializer_list>

#include "math/batch.h"

namespace penumbra {

// One body compiled three times, the version for the CPU picked when the program is loaded
// (GCC's target_clones, math/batch.h): each of the scramble's 32-bit multiplies is one instruction
// under SSE4.1 (pmulld), five under SSE2; AVX2 takes a block of 8 lanes at once. No "fma" among
// the targets: the arithmetic is integer, and a conversion of integers below 2²⁴ (exact), so
// every version gives the same bits.
PENUMBRA_TARGET_CLONES("avx2", "sse4.1", "default")
void ScrambledSobol2D::points(const ScrambledSobol2D& a, const ScrambledSobol2D& b, uint32_t first, int count,
                              float* __restrict u, float* __restrict v) {
    if (count == kHalfBlock) {  // one block: a's 4 lanes, then b's
        const uint32_t ax = a.seedX(), ay = a.seedY(), bx = b.seedX(), by = b.seedY();
        for (int i = 0; i < kBlock; ++i) {
            const bool inB = i >= kHalfBlock;
            pointOf(first + uint32_t(i % kHalfBlock), inB ? bx : ax, inB ? by : ay, u[i], v[i]);
        }
        return;
    }
    // A loop per sequence, each with its seeds as constants, and whole blocks of lanes, so that
    // no lane runs in a loop's scalar remainder (counts of 4 or 12 lanes per loop, or a per-lane
    // pick of the sequence over the loop, cost it half its speed: callgrind).
    for (const ScrambledSobol2D* s : {&a, &b}) {
        const uint32_t seedX = s->seedX(), seedY = s->seedY();
        for (int block = 0; block < count; block += kBlock)
            for (int i = 0; i < kBlock; ++i)
                pointOf(first + uint32_t(block + i), seedX, seedY, u[block + i], v[block + i]);
        u += count;
        v += count;
    }
}

}  // namespace penumbra
