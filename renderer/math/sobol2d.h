// Owen-scrambled 2D Sobol' points (Burley 2020, "Practical Hash-based Owen Scrambling").
// Every prefix of 2^k points is stratified over the 2^k elementary intervals of the unit
// square (a (0,2)-sequence), so a sampler may stop after any power of two and still hold
// a jittered stratification; each scrambled point is uniform on [0,1)², which is what makes
// per-point estimates unbiased.
#pragma once

#include <cstdint>

#include "math/hash.h"

namespace penumbra {

inline uint32_t reverseBits32(uint32_t x) {
    x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
    x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
    x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
    return (x >> 16) | (x << 16);
}

// Laine–Karras style hash that only lets higher bits depend on lower ones; applied to the
// bit-reversed value it is a nested uniform (Owen) scramble.
inline uint32_t laineKarras(uint32_t x, uint32_t seed) {
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return x;
}

inline uint32_t owenScramble(uint32_t x, uint32_t seed) { return reverseBits32(laineKarras(reverseBits32(x), seed)); }

// Point `index` of the scrambled sequence identified by `seed`, in [0,1)².
// The index is not shuffled (Burley's extra step): each stream uses a single 2D pair with a
// scramble of its own, so there are no other dimensions to decorrelate from.
// Both dimensions are built bit-reversed, which is the domain the scramble works in: the first
// is the radical inverse reverse(index), so its scramble is reverse(LK(index)); the second is
// the Sobol' matrix with direction numbers v_k = v_{k-1} ^ (v_{k-1} >> 1), whose reversals
// r_k = r_{k-1} ^ (r_{k-1} << 1) give reverse(y) directly. Equal to owenScramble of each.
inline void sobol2D(uint32_t index, uint64_t seed, float& u, float& v) {
    uint32_t yReversed = 0;
    for (uint32_t bits = index, dir = 1u; bits != 0; bits >>= 1, dir ^= dir << 1)
        if (bits & 1u) yReversed ^= dir;
    const uint64_t scramble = mix64(seed);
    const uint32_t x = reverseBits32(laineKarras(index, uint32_t(scramble)));
    const uint32_t y = reverseBits32(laineKarras(yReversed, uint32_t(scramble >> 32)));
    u = float(x >> 8) * 0x1p-24f;
    v = float(y >> 8) * 0x1p-24f;
}

}  // namespace penumbra
