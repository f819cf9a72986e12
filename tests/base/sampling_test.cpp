// Statistical properties of the sample generators: Owen-scrambled Sobol' prefixes are
// stratified, the per-point distribution is uniform (chi² at a stated level), values are
// deterministic functions of their keys, and the stratum grid covers the pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>
#include <vector>

#include "math/hash.h"
#include "math/sobol2d.h"

namespace penumbra {
namespace {

TEST(Sobol2D, PowerOfTwoPrefixesAreElementaryIntervalStratified) {
    // A (0,2)-sequence: the first 2^k points put exactly one point in every 2^a × 2^(k-a)
    // elementary interval, for every a.
    for (uint64_t seed : {0ull, 1ull, 12345ull}) {
        for (int k = 1; k <= 8; ++k) {
            const int n = 1 << k;
            for (int a = 0; a <= k; ++a) {
                std::set<std::pair<int, int>> cells;
                for (int i = 0; i < n; ++i) {
                    float u, v;
                    sobol2D(uint32_t(i), seed, u, v);
                    ASSERT_GE(u, 0.0f);
                    ASSERT_LT(u, 1.0f);
                    cells.insert({int(u * float(1 << a)), int(v * float(1 << (k - a)))});
                }
                EXPECT_EQ(int(cells.size()), n) << "seed " << seed << " k " << k << " a " << a;
            }
        }
    }
}

TEST(Sobol2D, SecondDimensionEqualsItsDirectionNumbers) {
    // The definition: XOR of the reversed direction numbers r_k = r_{k-1} ^ (r_{k-1} << 1) of
    // the index's set bits; every 16-bit index and a spread of larger ones.
    auto definition = [](uint32_t index) {
        uint32_t y = 0;
        for (uint32_t bits = index, dir = 1u; bits != 0; bits >>= 1, dir ^= dir << 1)
            if (bits & 1u) y ^= dir;
        return y;
    };
    for (uint32_t i = 0; i < (1u << 16); ++i) ASSERT_EQ(sobolSecondReversed(i), definition(i)) << i;
    for (uint64_t k = 0; k < 100000; ++k) {
        const uint32_t i = uint32_t(mix64(k));
        ASSERT_EQ(sobolSecondReversed(i), definition(i)) << i;
    }
}

TEST(Sobol2D, ReverseBits32MatchesItsDefinition) {
    EXPECT_EQ(reverseBits32(1u), 0x80000000u);
    EXPECT_EQ(reverseBits32(0x0000f00du), 0xb00f0000u);
    for (uint64_t k = 0; k < 100000; ++k) {
        const uint32_t x = uint32_t(mix64(k));
        uint32_t reversed = 0;
        for (int bit = 0; bit < 32; ++bit) reversed |= ((x >> bit) & 1u) << (31 - bit);
        ASSERT_EQ(reverseBits32(x), reversed) << x;
    }
}

// The pair's points run as vector instructions, a block of lanes at a time; each lane must be the
// lone point's bits, wherever the numbers start (some wrap past 2³²), for a half block (both
// sequences in one vector) and for whole blocks.
TEST(Sobol2D, PairPointsEqualSinglePoints) {
    for (uint64_t k = 0; k < 2000; ++k) {
        const ScrambledSobol2D a(mix64(k)), b(mix64(k) + 1);
        const uint32_t first = k % 3 == 0 ? uint32_t(k) : uint32_t(mix64(k + 7)) | (k % 3 == 1 ? 0xffffff00u : 0u);
        const int blocks = int(k % 5);  // 0: a half block
        const int count = blocks == 0 ? ScrambledSobol2D::kHalfBlock : blocks * ScrambledSobol2D::kBlock;
        float u[80], v[80];
        ScrambledSobol2D::points(a, b, first, count, u, v);
        for (int i = 0; i < 2 * count; ++i) {
            float ui, vi;
            (i < count ? a : b).point(first + uint32_t(i % count), ui, vi);
            ASSERT_EQ(std::memcmp(&u[i], &ui, sizeof ui), 0) << k << " lane " << i;
            ASSERT_EQ(std::memcmp(&v[i], &vi, sizeof vi), 0) << k << " lane " << i;
        }
    }
}

TEST(Sobol2D, EachPointIsUniformOverSeeds) {
    // Point 5 of many independently scrambled sequences: chi² over 16×16 cells.
    // 255 degrees of freedom; the 1e-6 upper quantile is about 390.
    const int cells = 16, n = 256 * 200;
    std::vector<int> counts(cells * cells, 0);
    for (int s = 0; s < n; ++s) {
        float u, v;
        sobol2D(5, uint64_t(s), u, v);
        ++counts[size_t(int(u * cells) * cells + int(v * cells))];
    }
    const double expected = double(n) / (cells * cells);
    double chi2 = 0;
    for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
    EXPECT_LT(chi2, 390.0);
}

TEST(SampleStream, DeterministicAndKeyed) {
    SampleStream a(hashWords(7, 11)), b(hashWords(7, 11)), c(hashWords(7, 12));
    for (int i = 0; i < 16; ++i) {
        const float x = a.next();
        EXPECT_EQ(x, b.next());
        EXPECT_NE(x, c.next());
        EXPECT_GE(x, 0.0f);
        EXPECT_LT(x, 1.0f);
    }
}

TEST(SampleStream, MeanAndVarianceOfUniform) {
    // 1e6 draws: mean 1/2 and variance 1/12, each within 6 standard errors.
    const int n = 1000000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
        SampleStream s(hashWords(99, uint64_t(i)));
        const double x = s.next();
        sum += x;
        sum2 += x * x;
    }
    const double mean = sum / n, var = sum2 / n - mean * mean;
    EXPECT_NEAR(mean, 0.5, 6 * std::sqrt(1.0 / 12 / n));
    EXPECT_NEAR(var, 1.0 / 12, 6 * std::sqrt(1.0 / 180 / n));
}

}  // namespace
}  // namespace penumbra
