// Properties of the lattice noise (textures/noise.h) and its octave sums (textures/fbm.h):
// deterministic per seed and different across seeds; zero on the lattice (gradient noise);
// bounded by the stated bound over 10⁶ points; zero mean (within 5 standard errors) and the same
// variance in two far-apart regions (within 5 standard errors of the difference); analytic
// gradients equal central differences; fbm octave n adds exactly a·qⁿ⁻¹·n(f·2ⁿ⁻¹·p).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/error.h"
#include "math/hash.h"
#include "support/gradient_check.h"
#include "textures/fbm.h"
#include "textures/noise.h"

namespace penumbra {
namespace {

constexpr Interpolation kBothKinds[] = {Interpolation::Quintic, Interpolation::Cosine};

const char* kindName(Interpolation kind) { return kind == Interpolation::Quintic ? "quintic" : "cosine"; }

using test::centralDifference;  // the step actually taken in float (support/gradient_check.h)
using test::pointsInBox;        // uniform in [lo, lo + size)³, a pure function of the key

struct Moments {
    double mean, meanStdError, variance, varianceStdError;
};

// Sample mean and variance with their standard errors estimated from the sample itself:
// SE(mean) = s/√N, SE(variance) = √(Var[(x − x̄)²]/N).
Moments moments(const std::vector<double>& x) {
    const double count = double(x.size());
    double sum = 0;
    for (double v : x) sum += v;
    const double mean = sum / count;
    double m2 = 0, m4 = 0;
    for (double v : x) {
        const double d2 = (v - mean) * (v - mean);
        m2 += d2;
        m4 += d2 * d2;
    }
    m2 /= count;
    m4 /= count;
    return {mean, std::sqrt(m2 / count), m2, std::sqrt((m4 - m2 * m2) / count)};
}

// The gradient criterion of this file: relative error below 1e-3 where |g| ≥ 0.1, absolute
// error below 1e-4 (1e-3 of 0.1) where the gradient is smaller. The float rounding of the two
// samples (~3e-8 each) gives every central difference with h = 1e-3 an absolute floor of
// ~3e-5, so a relative test is meaningless near critical points; typical |∇n| is about 1.
::testing::AssertionResult gradientsAgree(const Vec3& analytic, const Vec3& numeric) {
    return test::gradientsAgreeAbove(analytic, numeric, 0.1);
}

TEST(PerlinNoise, DeterministicForASeed) {
    for (Interpolation kind : kBothKinds) {
        const PerlinNoise a(1234, kind), b(1234, kind);
        for (const Vec3& p : pointsInBox(1, 1000, Vec3(-50, -50, -50), 100)) {
            ASSERT_EQ(a.noise(p), b.noise(p)) << kindName(kind);
            ASSERT_EQ(a.gradient(p), b.gradient(p)) << kindName(kind);
        }
    }
}

TEST(PerlinNoise, DifferentSeedsGiveDifferentNoise) {
    for (Interpolation kind : kBothKinds) {
        const uint64_t seeds[] = {0, 1, 2, 0xdeadbeefull, ~0ull};
        for (uint64_t s1 : seeds) {
            for (uint64_t s2 : seeds) {
                if (s1 >= s2) continue;
                const PerlinNoise a(s1, kind), b(s2, kind);
                int same = 0, total = 0;
                for (const Vec3& p : pointsInBox(2, 1000, Vec3(-50, -50, -50), 100)) {
                    same += a.noise(p) == b.noise(p);
                    ++total;
                }
                // Two independent fields agree only by accident (on lattice points, for instance).
                EXPECT_LT(same, total / 100) << kindName(kind) << " seeds " << s1 << ", " << s2;
            }
        }
    }
}

TEST(PerlinNoise, GradientNoiseIsZeroOnTheLattice) {
    for (uint64_t seed : {0ull, 7ull, 99991ull}) {
        const PerlinNoise noise(seed);
        for (int i = -3; i <= 3; ++i) {
            for (int j = -3; j <= 3; ++j) {
                for (int k = -3; k <= 3; ++k) {
                    const Vec3 p(float(i), float(j) + 256.0f * float(i), float(k) - 1e6f);
                    EXPECT_EQ(noise.noise(p), 0.0f);
                    // There the gradient is the corner's own lattice gradient, an edge vector of length √2.
                    EXPECT_NEAR(length(noise.gradient(p)), std::sqrt(2.0f), 1e-6f);
                }
            }
        }
        // Floats ≥ 2^31 are all lattice points.
        EXPECT_EQ(noise.noise(Vec3(0x1p31f, -0x1p40f, 3e30f)), 0.0f);
    }
}

TEST(PerlinNoise, BoundedOverAMillionPoints) {
    // 10⁶ uniform points over one full period of the lattice, for each kind.
    for (Interpolation kind : kBothKinds) {
        const PerlinNoise noise(42, kind);
        SampleStream stream(3);
        float maxAbs = 0;
        for (int i = 0; i < 1000000; ++i) {
            const float x = stream.next(), y = stream.next(), z = stream.next();
            maxAbs = std::max(maxAbs, std::abs(noise.noise(Vec3(x, y, z) * 256.0f)));
        }
        EXPECT_LE(maxAbs, noise.bound()) << kindName(kind);
        // The bound is not loose by much: the samples come within 5% of it.
        EXPECT_GT(maxAbs, 0.95f * noise.bound()) << kindName(kind);
        RecordProperty(std::string("max_abs_") + kindName(kind), std::to_string(maxAbs));
    }
    EXPECT_FLOAT_EQ(PerlinNoise(0).bound(), PerlinNoise::kGradientNoiseBound);
    EXPECT_FLOAT_EQ(PerlinNoise(0, Interpolation::Cosine).bound(), 255.0f / 256.0f);
}

TEST(PerlinNoise, MeanIsZeroAndVarianceIsTheSameFarApart) {
    // Two regions 64 units wide, the second 10 368 units away in x — 40.5 periods, so modulo the
    // 256-periodic lattice the two regions share no cell and the test is not comparing a region
    // with itself. 10⁵ points each in 262 144 cells: nearly independent samples.
    for (Interpolation kind : kBothKinds) {
        const PerlinNoise noise(5, kind);
        std::vector<double> near, far;
        for (const Vec3& p : pointsInBox(4, 100000, Vec3(0, 0, 0), 64)) near.push_back(noise.noise(p));
        for (const Vec3& p : pointsInBox(5, 100000, Vec3(10368, -20, 3), 64)) far.push_back(noise.noise(p));
        const Moments a = moments(near), b = moments(far);
        EXPECT_LT(std::abs(a.mean), 5 * a.meanStdError) << kindName(kind);
        EXPECT_LT(std::abs(b.mean), 5 * b.meanStdError) << kindName(kind);
        EXPECT_LT(std::abs(a.variance - b.variance), 5 * std::hypot(a.varianceStdError, b.varianceStdError))
            << kindName(kind) << " variances " << a.variance << " and " << b.variance;
        // Not a constant field: gradient noise has variance ≈ 0.07, value noise ≈ 0.14.
        EXPECT_GT(a.variance, 0.05) << kindName(kind);
    }
}

TEST(PerlinNoise, GradientMatchesCentralDifferences) {
    const float h = 1e-3f;
    for (Interpolation kind : kBothKinds) {
        for (uint64_t seed : {0ull, 3ull}) {
            const PerlinNoise noise(seed, kind);
            const auto f = [&](const Vec3& q) { return noise.noise(q); };
            int tested = 0;
            for (const Vec3& p : pointsInBox(6 + seed, 2000, Vec3(-4, -4, -4), 8)) {
                if (kind == Interpolation::Cosine) {
                    // The cosine weight is only C¹ (s″ jumps at cell faces): a difference that
                    // straddles a face has an O(h) error, so stay 2h away from faces.
                    bool nearFace = false;
                    for (size_t a = 0; a < 3; ++a) {
                        const float t = p[a] - std::floor(p[a]);
                        nearFace |= t < 2 * h || t > 1 - 2 * h;
                    }
                    if (nearFace) continue;
                }
                ASSERT_TRUE(gradientsAgree(noise.gradient(p), centralDifference(f, p, h)))
                    << kindName(kind) << " seed " << seed << " at (" << p.x << ", " << p.y << ", " << p.z << ")";
                Vec3 g;
                EXPECT_EQ(noise.noiseAndGradient(p, g), noise.noise(p));
                EXPECT_EQ(g, noise.gradient(p));
                ++tested;
            }
            EXPECT_GT(tested, 1900);
        }
    }
}

TEST(PerlinNoise, PeriodicWithPeriod256) {
    for (Interpolation kind : kBothKinds) {
        const PerlinNoise noise(11, kind);
        // Multiples of 1/64 below 64, so p + 256·m is exact in float.
        SampleStream stream(7);
        for (int i = 0; i < 100; ++i) {
            const Vec3 p(std::floor(stream.next() * 4096) / 64, std::floor(stream.next() * 4096) / 64,
                         std::floor(stream.next() * 4096) / 64);
            EXPECT_EQ(noise.noise(p), noise.noise(p + Vec3(256, -512, 2560))) << kindName(kind);
        }
    }
}

TEST(PerlinNoise, NonFiniteInputGivesZero) {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    for (Interpolation kind : kBothKinds) {
        const PerlinNoise noise(1, kind);
        for (const Vec3& p : {Vec3(nan, 0, 0), Vec3(0, inf, 0), Vec3(0.5f, 0.5f, -inf)}) {
            EXPECT_EQ(noise.noise(p), 0.0f);
            EXPECT_EQ(noise.gradient(p), Vec3());
        }
    }
}

TEST(PerlinNoise, ValueNoiseInterpolatesTheLatticeValues) {
    // On the lattice, value noise is the lattice value (2h + 1)/256 − 1 of the shared hash.
    const PerlinNoise noise(8, Interpolation::Cosine);
    for (int i = 0; i < 5; ++i) {
        for (int j = 250; j < 262; ++j) {
            const float expected = float(2 * noise.latticeHash(i, j % 256, 3) + 1) / 256.0f - 1.0f;
            EXPECT_FLOAT_EQ(noise.noise(Vec3(float(i), float(j), 3.0f)), expected);
        }
    }
}

// ---- fBm and turbulence ----

TEST(Fbm, OneOctaveIsAmplitudeTimesNoiseAtFrequency) {
    const PerlinNoise noise(21);
    const FbmParams params{1, 0.5f, 2.3f, 0.7f};
    const Fbm fbm(noise, params);
    for (const Vec3& p : pointsInBox(8, 500, Vec3(-10, -10, -10), 20)) {
        EXPECT_EQ(fbm.value(p), 0.7f * noise.noise(p * 2.3f));
        EXPECT_EQ(fbm.turbulence(p), 0.7f * std::abs(noise.noise(p * 2.3f)));
    }
}

TEST(Fbm, OctaveKAddsItsTermAtFrequencyTimesTwoToTheK) {
    // fbm(n) − fbm(n−1) = a·q^k·n(f·2^k·p) with k = n − 1, for every n up to 16.
    for (Interpolation kind : kBothKinds) {
        const PerlinNoise noise(31, kind);
        const float a = 1.3f, q = 0.6f, f = 0.37f;
        for (int n = 2; n <= Fbm::kMaxOctaves; ++n) {
            const Fbm coarse(noise, {n - 1, q, f, a}), fine(noise, {n, q, f, a});
            const int k = n - 1;
            const float frequencyK = f * std::ldexp(1.0f, k), amplitudeK = a * std::pow(q, float(k));
            for (const Vec3& p : pointsInBox(9 + uint64_t(n), 50, Vec3(-3, -3, -3), 6)) {
                const float term = amplitudeK * noise.noise(p * frequencyK);
                // The sums differ in rounding only: a few ulps of the sum's scale (≤ a/(1−q)).
                EXPECT_NEAR(fine.value(p) - coarse.value(p), term, 1e-6f) << kindName(kind) << " n " << n;
                EXPECT_NEAR(fine.turbulence(p) - coarse.turbulence(p), std::abs(term), 1e-6f)
                    << kindName(kind) << " n " << n;
            }
        }
    }
}

TEST(Fbm, BoundedByItsBound) {
    const PerlinNoise noise(17);
    const Fbm fbm(noise, {6, 0.7f, 1.0f, 0.8f});
    const float expectedBound = PerlinNoise::kGradientNoiseBound * 0.8f * (1 - std::pow(0.7f, 6.0f)) / (1 - 0.7f);
    EXPECT_NEAR(fbm.bound(), expectedBound, 1e-5f);
    for (const Vec3& p : pointsInBox(10, 20000, Vec3(0, 0, 0), 64)) {
        EXPECT_LE(std::abs(fbm.value(p)), fbm.bound());
        const float t = fbm.turbulence(p);
        EXPECT_GE(t, 0.0f);
        EXPECT_LE(t, fbm.bound());
    }
}

TEST(Fbm, GradientMatchesCentralDifferences) {
    // Four octaves up to frequency 1.5·8 = 12 lattice cells per unit: h = 1e-4 keeps the
    // stencil at ~1e-3 of the finest cell, and the values are O(1), so the rounding floor is
    // ~3e-4 absolute against gradients of ~10 (each octave adds ~a·f·|∇n| for q = ½).
    const float h = 1e-4f;
    const PerlinNoise noise(41);
    const Fbm fbm(noise, {4, 0.5f, 1.5f, 1.0f});
    const auto f = [&](const Vec3& q) { return fbm.value(q); };
    for (const Vec3& p : pointsInBox(11, 1000, Vec3(-2, -2, -2), 4)) {
        const Vec3 g = fbm.gradient(p), numeric = centralDifference(f, p, h);
        const double error = length(Vec3d(g) - Vec3d(numeric));
        ASSERT_LT(error, 1e-3 * std::max(double(length(g)), 1.0))
            << "at (" << p.x << ", " << p.y << ", " << p.z << ") |g| " << length(g);
        Vec3 g2;
        EXPECT_EQ(fbm.valueAndGradient(p, g2), fbm.value(p));
        EXPECT_EQ(g2, g);
    }
}

TEST(Fbm, TurbulenceGradientMatchesCentralDifferencesAwayFromKinks) {
    // |n| has a kink where an octave crosses zero; points whose stencil could straddle one
    // (|n_k| below 2h·f_k·|∇n_k|·2, per octave k) are skipped.
    const float h = 1e-4f;
    const PerlinNoise noise(43);
    const FbmParams params{3, 0.5f, 1.0f, 1.0f};
    const Fbm fbm(noise, params);
    const auto f = [&](const Vec3& q) { return fbm.turbulence(q); };
    int tested = 0;
    for (const Vec3& p : pointsInBox(12, 1000, Vec3(-2, -2, -2), 4)) {
        bool nearKink = false;
        float frequency = params.frequency;
        for (int k = 0; k < params.octaves; ++k, frequency *= 2) {
            const Vec3 pk = p * frequency;
            nearKink |= std::abs(noise.noise(pk)) < 4 * h * frequency * length(noise.gradient(pk)) + 1e-5f;
        }
        if (nearKink) continue;
        const Vec3 g = fbm.turbulenceGradient(p), numeric = centralDifference(f, p, h);
        const double error = length(Vec3d(g) - Vec3d(numeric));
        ASSERT_LT(error, 1e-3 * std::max(double(length(g)), 1.0)) << "at (" << p.x << ", " << p.y << ", " << p.z << ")";
        ++tested;
    }
    EXPECT_GT(tested, 900);
}

TEST(Fbm, ShiftedIsTheSameSumAtTheOffsetPoint) {
    // Exact where p + o is exact in float: dyadic p and o, both kinds, many octaves.
    for (Interpolation kind : kBothKinds) {
        const Fbm fbm(PerlinNoise(51, kind), {9, 0.55f, 0.75f, 1.2f});
        const Vec3 offset(1000.5f, -300.25f, 77.125f);
        const Fbm fbmAtOffset = fbm.shifted(offset);
        EXPECT_EQ(fbmAtOffset.offset(), offset);
        SampleStream stream(13);
        for (int i = 0; i < 300; ++i) {
            const Vec3 p(std::floor(stream.next() * 512) / 64 - 4, std::floor(stream.next() * 512) / 64 - 4,
                         std::floor(stream.next() * 512) / 64 - 4);
            EXPECT_NEAR(fbmAtOffset.value(p), fbm.value(p + offset), 1e-6f) << kindName(kind);
            EXPECT_NEAR(fbmAtOffset.turbulence(p), fbm.turbulence(p + offset), 1e-6f) << kindName(kind);
            const Vec3 g = fbmAtOffset.gradient(p), gNaive = fbm.gradient(p + offset);
            EXPECT_LT(length(g - gNaive), 1e-5f * std::max(length(g), 1.0f)) << kindName(kind);
        }
    }
    // At arbitrary points the naive p + o rounds p to the ulp of 1000 (6e-5): they agree to
    // about that times the gradient, the shifted sum being the accurate one.
    const Fbm fbm(PerlinNoise(52), FbmParams());
    const Vec3 offset(1000.3183f, 17.1828f, 31.4159f);
    const Fbm fbmAtOffset = fbm.shifted(offset);
    for (const Vec3& p : pointsInBox(14, 300, Vec3(-2, -2, -2), 4))
        EXPECT_NEAR(fbmAtOffset.value(p), fbm.value(p + offset), 2e-3f);
    // Offsets add up; zero offset is the identity.
    EXPECT_EQ(fbm.shifted(Vec3()).value(Vec3(0.3f, 0.2f, 0.1f)), fbm.value(Vec3(0.3f, 0.2f, 0.1f)));
    const Fbm twice = fbm.shifted(Vec3(2, 0, 0)).shifted(Vec3(0.5f, 1, 0));
    EXPECT_NEAR(twice.value(Vec3(0.25f, 0.5f, 0.75f)), fbm.value(Vec3(2.75f, 1.5f, 0.75f)), 1e-6f);
}

TEST(Fbm, ValidatesItsParameters) {
    EXPECT_EQ(validateFbm(FbmParams()), "");
    EXPECT_EQ(validateFbm({16, 0.0f, 1e-3f, -2.0f}), "");
    EXPECT_EQ(validateFbm({1, 1.0f, 100.0f, 0.0f}), "");
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const FbmParams invalid[] = {
        {0, 0.5f, 1, 1}, {17, 0.5f, 1, 1},   {4, -0.1f, 1, 1}, {4, 1.1f, 1, 1},  {4, nan, 1, 1},
        {4, 0.5f, 0, 1}, {4, 0.5f, -1, 1}, {4, 0.5f, inf, 1}, {4, 0.5f, 1, nan}, {4, 0.5f, 1, inf},
    };
    for (const FbmParams& params : invalid) {
        EXPECT_NE(validateFbm(params), "") << params.octaves << " " << params.persistence << " " << params.frequency
                                           << " " << params.amplitude;
        EXPECT_THROW(Fbm(PerlinNoise(0), params), Error);
    }
    EXPECT_NE(validateFbm({17, 0.5f, 1, 1}).find("1..16"), std::string::npos);
}

}  // namespace
}  // namespace penumbra
