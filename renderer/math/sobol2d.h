// Owen-scrambled 2D Sobol' points (Burley 2020, "Practical Hash-based Owen Scrambling").
// Every prefix of 2^k points is stratified over the 2^k elementary intervals of the unit
// square (a (0,2)-sequence), so a sampler may stop after any power of two and still hold
// a jittered stratification; each scrambled point is uniform on [0,1)², which is what makes
// per-point estimates unbiased.
#pragma once

#include <cstdint>

#include "math/hash.h"

namespace penumbra {

// The swaps of bytes, bits, pairs, nibbles and halves commute; bytes go first so that GCC does
// not see the last two steps as a byte swap (bswap, which SSE2 cannot do on vectors) and loops
// over reverseBits32 vectorise.
inline uint32_t reverseBits32(uint32_t x) {
    x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
    x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
    x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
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

// The second Sobol' dimension in the bit-reversed domain: its direction numbers reversed are
// the rows of Pascal's triangle mod 2 (r_k = r_{k-1} ^ (r_{k-1} << 1), i.e. (1 + z)^k), so
// reverse(y) = Σ_k bit_k(index)·(1 + z)^k = B(1 + z) with B the index's bit polynomial. That
// Taylor shift splits B = B0 + w^s·B1 and uses (1 + z)^s = 1 + z^s for s a power of two:
// B(1 + z) = B0(1 + z) + B1(1 + z) + z^s·B1(1 + z), i.e. each block's upper half is XORed onto
// its lower half, for s = 1, 2, 4, 8, 16 — five steps instead of a loop over the index's bits.
inline uint32_t sobolSecondReversed(uint32_t index) {
    index ^= (index & 0xaaaaaaaau) >> 1;
    index ^= (index & 0xccccccccu) >> 2;
    index ^= (index & 0xf0f0f0f0u) >> 4;
    index ^= (index & 0xff00ff00u) >> 8;
    index ^= (index & 0xffff0000u) >> 16;
    return index;
}

// A coordinate's 32 bits (already reversed back from the scramble's domain) as a float in [0,1):
// its top 24 bits, below 2²⁴, so the signed conversion (which SSE2 has) is exact.
inline float sobolUnitFloat(uint32_t bits) { return float(int32_t(bits >> 8)) * 0x1p-24f; }

// The scrambled sequence identified by `seed`; its points lie in [0,1)².
// The index is not shuffled (Burley's extra step): each stream uses a single 2D pair with a
// scramble of its own, so there are no other dimensions to decorrelate from.
// Both dimensions are built bit-reversed, which is the domain the scramble works in: the first
// is the radical inverse reverse(index), so its scramble is reverse(LK(index)); the second is
// reverse(sobolSecondReversed(index)) — an Owen scramble of each, reverse(LK(reverse(x))).
class ScrambledSobol2D {
  public:
    // The seed is mixed once here, not once per point.
    explicit constexpr ScrambledSobol2D(uint64_t seed) : scramble_(mix64(seed)) {}

    // Points first, first + 1, …, first + count − 1 (wrapping past 2³²) of sequences a and b in
    // one call: a's as lanes [0, count) of u and v, b's as lanes [count, 2·count) (a quad light's
    // two streams), for count kHalfBlock or a multiple of kBlock. Each lane is independent 32-bit
    // integer arithmetic (shifts, masks, multiplies; no byte swap, which SSE2 lacks), so the
    // loops run as vector instructions (sobol2d.cpp: AVX2's or SSE4.1's where the CPU has them),
    // a block of lanes as one AVX2 vector, and a call of many blocks runs their chains of
    // dependent multiplies side by side.
    static constexpr int kBlock = 8, kHalfBlock = kBlock / 2;
    static void points(const ScrambledSobol2D& a, const ScrambledSobol2D& b, uint32_t first, int count,
                       float* __restrict u, float* __restrict v);
    // One point, inline (a camera sample's): scalar code either way.
    void point(uint32_t index, float& u, float& v) const { pointOf(index, seedX(), seedY(), u, v); }

    // The arithmetic of one lane: point()'s and points()'s.
    static void pointOf(uint32_t index, uint32_t seedX, uint32_t seedY, float& u, float& v) {
        u = sobolUnitFloat(reverseBits32(laineKarras(index, seedX)));
        v = sobolUnitFloat(reverseBits32(laineKarras(sobolSecondReversed(index), seedY)));
    }

  private:
    uint32_t seedX() const { return uint32_t(scramble_); }
    uint32_t seedY() const { return uint32_t(scramble_ >> 32); }

    uint64_t scramble_;
};

// Burley's index shuffle: a nested uniform scramble of the index's bits, read from the lowest
// (bit k of the result depends on bits k and above of `index` only). It permutes every aligned
// block of 2^k indices onto an aligned block of 2^k, so a prefix of 2^k shuffled points is still
// an elementary net; what it removes is the fixed tie between the index's low bits and the point's
// strata that two sequences read with related indices would share.
inline uint32_t owenShuffledIndex(uint32_t index, uint32_t seed) { return reverseBits32(laineKarras(reverseBits32(index), seed)); }

// Point `index` of the sequence identified by `seed`.
inline void sobol2D(uint32_t index, uint64_t seed, float& u, float& v) { ScrambledSobol2D(seed).point(index, u, v); }

}  // namespace penumbra
