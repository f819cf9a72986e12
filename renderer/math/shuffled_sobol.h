// ShuffledSobol2D: a pixel's camera-sample points, point owenShuffledIndex(s, shuffleSeed) of the
// scrambled sequence ScrambledSobol2D(seed) (math/sobol2d.h) for sample s, bit for bit. The
// shuffle, the scramble and the two coordinates are chains of dependent 32-bit multiplies (the
// scramble's), which one point at a time waits on in turn; points() makes a chunk of consecutive
// samples' points in one vector call, running the chains side by side. A chunk costs a call and
// the vector constants, so below ~4 points one at a time is cheaper (callgrind, default.json:
// per camera sample 125 instructions fewer at 1 spp, 88 at 2; the chunks 42 fewer at 4 spp, 74 at
// 16), and point() does that in scalar code: each of its reversals starts with a byte swap (one
// instruction; SSE2 has none for vectors), and the coordinates' two run as one 64-bit reversal.
// tests/base/shuffled_sobol_test.cpp checks both against ScrambledSobol2D.
#pragma once

#include <cstdint>

#include "math/hash.h"
#include "math/sobol2d.h"

namespace penumbra {

// reverseBits32's result: bytes swapped, then the bits within each byte.
inline uint32_t reverseBitsScalar32(uint32_t x) {
    x = __builtin_bswap32(x);
    x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
    return ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
}

// The 64-bit reversal: reverse(hi · 2³² + lo) = reverse32(lo) · 2³² + reverse32(hi).
inline uint64_t reverseBitsScalar64(uint64_t x) {
    x = __builtin_bswap64(x);
    x = ((x >> 1) & 0x5555555555555555ull) | ((x & 0x5555555555555555ull) << 1);
    x = ((x >> 2) & 0x3333333333333333ull) | ((x & 0x3333333333333333ull) << 2);
    return ((x >> 4) & 0x0f0f0f0f0f0f0f0full) | ((x & 0x0f0f0f0f0f0f0f0full) << 4);
}

class ShuffledSobol2D {
  public:
    // Samples per chunk: one AVX2 vector of 32-bit lanes; chunks of fewer than kMinChunk samples
    // are cheaper one point at a time (the header's measurement).
    static constexpr int kChunk = 8, kMinChunk = 4;

    // ScrambledSobol2D(seed)'s scramble (its seed mixed once), and the shuffle's seed.
    constexpr ShuffledSobol2D(uint64_t seed, uint32_t shuffleSeed) : scramble_(mix64(seed)), shuffleSeed_(shuffleSeed) {}

    // The point of sample s, in [0,1)².
    void point(uint32_t s, float& u, float& v) const {
        const uint32_t index = reverseBitsScalar32(laineKarras(reverseBitsScalar32(s), shuffleSeed_));
        const uint32_t seedX = uint32_t(scramble_), seedY = uint32_t(scramble_ >> 32);
        const uint64_t both = reverseBitsScalar64(uint64_t(laineKarras(sobolSecondReversed(index), seedY)) << 32 |
                                                  laineKarras(index, seedX));
        u = sobolUnitFloat(uint32_t(both >> 32));
        v = sobolUnitFloat(uint32_t(both));
    }

    // The points of samples first, first + 1, …, first + count − 1 (wrapping past 2³²), in [0,1)²,
    // for 0 < count ≤ kChunk. Each lane is independent integer arithmetic, so the loop runs as
    // vector instructions (shuffled_sobol.cpp: AVX2's or SSE4.1's where the CPU has them).
    void points(uint32_t first, int count, float* __restrict u, float* __restrict v) const;

  private:
    uint64_t scramble_;
    uint32_t shuffleSeed_;
};

}  // namespace penumbra
