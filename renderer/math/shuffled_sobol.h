// ShuffledSobol2D: a pixel's camera-sample points, point owenShuffledIndex(s, shuffleSeed) of the
// scrambled sequence ScrambledSobol2D(seed) (math/sobol2d.h) for sample s, bit for bit, made a
// chunk of consecutive samples at a time: the shuffle, the scramble and the two coordinates are
// long chains of dependent 32-bit multiplies (the scramble's), and one vector call for a chunk
// runs the chunk's chains side by side where a point at a time waited on each in turn.
// tests/base/shuffled_sobol_test.cpp checks it against ScrambledSobol2D.
#pragma once

#include <cstdint>

#include "math/hash.h"

namespace penumbra {

class ShuffledSobol2D {
  public:
    // Samples per chunk: one AVX2 vector of 32-bit lanes.
    static constexpr int kChunk = 8;

    // ScrambledSobol2D(seed)'s scramble (its seed mixed once), and the shuffle's seed.
    constexpr ShuffledSobol2D(uint64_t seed, uint32_t shuffleSeed) : scramble_(mix64(seed)), shuffleSeed_(shuffleSeed) {}

    // The points of samples first, first + 1, …, first + kChunk − 1 (wrapping past 2³²), in [0,1)².
    // Each lane is independent integer arithmetic, so the loop runs as vector instructions
    // (shuffled_sobol.cpp: AVX2's or SSE4.1's where the CPU has them).
    void points(uint32_t first, float* __restrict u, float* __restrict v) const;

  private:
    uint64_t scramble_;
    uint32_t shuffleSeed_;
};

}  // namespace penumbra
