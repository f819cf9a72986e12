// ShuffledSobol2D (math/shuffled_sobol.h) against its definition: sample s's point is the
// shuffled index's point of ScrambledSobol2D, bit for bit, made alone (point) and in every lane of
// chunks of every length (points); and the scalar reversals against reverseBits32.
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

// Keys and shuffle seeds as renderPixel draws them; chunks from 0 (every pixel's first) to past
// 2³² (the sample numbers wrap).
TEST(ShuffledSobol2D, EqualsTheShuffledPointOfScrambledSobol2D) {
    constexpr int n = ShuffledSobol2D::kChunk;
    for (uint64_t k = 0; k < 20000; ++k) {
        const uint64_t key = mix64(k);
        const uint32_t shuffleSeed = uint32_t(mix64(k + 1));
        const ShuffledSobol2D camera(key, shuffleSeed);
        const ScrambledSobol2D sequence(key);
        const int count = 1 + int(k % n);  // every chunk length
        for (uint32_t first : {uint32_t(k % 8) * uint32_t(n), uint32_t(mix64(k + 2)), uint32_t(-3)}) {
            float u[n], v[n];
            camera.points(first, count, u, v);
            for (int i = 0; i < count; ++i) {
                const uint32_t s = first + uint32_t(i);
                float uRef, vRef;
                sequence.point(owenShuffledIndex(s, shuffleSeed), uRef, vRef);
                ASSERT_EQ(std::memcmp(&u[i], &uRef, sizeof uRef), 0) << k << " sample " << s;
                ASSERT_EQ(std::memcmp(&v[i], &vRef, sizeof vRef), 0) << k << " sample " << s;
                float uOne, vOne;
                camera.point(s, uOne, vOne);
                ASSERT_EQ(std::memcmp(&uOne, &uRef, sizeof uRef), 0) << k << " sample " << s;
                ASSERT_EQ(std::memcmp(&vOne, &vRef, sizeof vRef), 0) << k << " sample " << s;
            }
        }
    }
}

}  // namespace
}  // namespace penumbra
