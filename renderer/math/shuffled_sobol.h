// ShuffledSobol2D: a camera sample's point, point owenShuffledIndex(s, shuffleSeed) of the
// scrambled sequence ScrambledSobol2D(seed) (math/sobol2d.h), bit for bit, in scalar code for one
// point at a time. The shuffle, the scramble and the two coordinates reverse bits four times:
// here each reversal starts with a byte swap (one instruction; the batch code avoids it, SSE2 has
// none for vectors), and the coordinates' two reversals run as one 64-bit reversal, whose halves
// come out swapped: renderPixel 405 → 375 instructions per camera sample on default.json (callgrind).
// tests/base/shuffled_sobol_test.cpp checks it against ScrambledSobol2D.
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

  private:
    uint64_t scramble_;
    uint32_t shuffleSeed_;
};

}  // namespace penumbra
