// ShuffledSobol2D (math/shuffled_sobol.h) against its definition: sample s's point is the
// shuffled index's point of ScrambledSobol2D, bit for bit, in every lane of a chunk.
#include <gtest/gtest.h>

#include <cstring>

#include "math/hash.h"
#include "math/shuffled_sobol.h"
#include "math/sobol2d.h"

namespace penumbra {
namespace {

// Keys and shuffle seeds as renderPixel draws them; chunks from 0 (every pixel's first) to past
// 2³² (the sample numbers wrap).
TEST(ShuffledSobol2D, EqualsTheShuffledPointOfScrambledSobol2D) {
    constexpr int n = ShuffledSobol2D::kChunk;
    for (uint64_t k = 0; k < 20000; ++k) {
        const uint64_t key = mix64(k);
        const uint32_t shuffleSeed = uint32_t(mix64(k + 1));
        const ShuffledSobol2D camera(key, shuffleSeed);
        const ScrambledSobol2D sequence(key);
        for (uint32_t first : {uint32_t(k % 8) * uint32_t(n), uint32_t(mix64(k + 2)), uint32_t(-3)}) {
            float u[n], v[n];
            camera.points(first, u, v);
            for (int i = 0; i < n; ++i) {
                const uint32_t s = first + uint32_t(i);
                float uRef, vRef;
                sequence.point(owenShuffledIndex(s, shuffleSeed), uRef, vRef);
                ASSERT_EQ(std::memcmp(&u[i], &uRef, sizeof uRef), 0) << k << " sample " << s;
                ASSERT_EQ(std::memcmp(&v[i], &vRef, sizeof vRef), 0) << k << " sample " << s;
            }
        }
    }
}

}  // namespace
}  // namespace penumbra
