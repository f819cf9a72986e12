// ShuffledSobol2D (math/shuffled_sobol.h) against its definition: the shuffled index's point of
// ScrambledSobol2D, bit for bit, and the scalar reversals against reverseBits32.
#include <gtest/gtest.h>

#include <cstring>

#include "math/hash.h"
#include "math/shuffled_sobol.h"
#include "math/sobol2d.h"

namespace penumbra {
namespace {

TEST(ShuffledSobol2D, ReversalsMatchReverseBits32) {
    for (uint64_t k = 0; k < 100000; ++k) {
        const uint64_t x = mix64(k);
        const uint32_t lo = uint32_t(x), hi = uint32_t(x >> 32);
        ASSERT_EQ(reverseBitsScalar32(lo), reverseBits32(lo)) << lo;
        ASSERT_EQ(reverseBitsScalar64(x), uint64_t(reverseBits32(lo)) << 32 | reverseBits32(hi)) << x;
    }
}

// Keys and shuffle seeds as renderPixel draws them, sample numbers from 0 (every pixel's first)
// to past 2³² (they wrap).
TEST(ShuffledSobol2D, EqualsTheShuffledPointOfScrambledSobol2D) {
    for (uint64_t k = 0; k < 20000; ++k) {
        const uint64_t key = mix64(k);
        const uint32_t shuffleSeed = uint32_t(mix64(k + 1));
        const ShuffledSobol2D camera(key, shuffleSeed);
        const ScrambledSobol2D sequence(key);
        for (uint32_t s : {uint32_t(k % 64), uint32_t(mix64(k + 2))}) {
            float u, v, uRef, vRef;
            camera.point(s, u, v);
            sequence.point(owenShuffledIndex(s, shuffleSeed), uRef, vRef);
            ASSERT_EQ(std::memcmp(&u, &uRef, sizeof u), 0) << k << " sample " << s;
            ASSERT_EQ(std::memcmp(&v, &vRef, sizeof v), 0) << k << " sample " << s;
        }
    }
}

}  // namespace
}  // namespace penumbra
