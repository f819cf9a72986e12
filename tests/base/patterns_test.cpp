// The patterns of textures/ give their documented values: with turbulence 0 the noise drops
// out and marble is triangleWave(|p|), wood fract(F·ρ), values checked at hand-computed points;
// with turbulence the formulas of the headers hold term by term; gradients equal central
// differences away from the bands' kinks and jumps; checker parities; ColorRamp endpoints,
// midpoints and clamping.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "core/error.h"
#include "math/hash.h"
#include "support/gradient_check.h"
#include "textures/checker_pattern.h"
#include "textures/fbm.h"
#include "textures/marble_pattern.h"
#include "textures/noise_pattern.h"
#include "textures/ramp.h"
#include "textures/waves.h"
#include "textures/wood_pattern.h"

namespace penumbra {
namespace {

constexpr double kTwoPi = 6.283185307179586;

using test::centralDifference;  // the step actually taken in float (support/gradient_check.h)
using test::pointsInBox;        // uniform in [lo, lo + size)³, a pure function of the key

// Richardson-extrapolated central difference (4·D(h/2) − D(h))/3, error O(h⁴): marble's
// curvature (|∇value| reaches ~35 with the defaults) gives the plain O(h²) quotient a
// truncation error of ~1e-3 at every h above the rounding floor of the float fbm values.
template <typename F>
Vec3 richardsonDifference(const F& f, const Vec3& p, float h) {
    const Vec3d coarse(centralDifference(f, p, h)), fine(centralDifference(f, p, h / 2));
    return Vec3((fine * 4.0 - coarse) / 3.0);
}

// The criterion of noise_test.cpp: |g − g_h| < 1e-3·max(|g|, 1).
::testing::AssertionResult gradientsAgree(const Vec3& analytic, const Vec3& numeric) {
    return test::gradientsAgreeAbove(analytic, numeric, 1.0);
}

// Distance of x from the nearest multiple of `period` (for staying off kinks and jumps).
double distanceToGrid(double x, double period) {
    const double f = x / period - std::floor(x / period);
    return std::min(f, 1.0 - f) * period;
}

// ---- waves ----

TEST(Waves, HandValues) {
    EXPECT_EQ(fract(2.25f), 0.25f);
    EXPECT_EQ(fract(-0.25f), 0.75f);
    EXPECT_EQ(fract(3.0f), 0.0f);
    EXPECT_LT(fract(-1e-9f), 1.0f);  // rounds to 1 − ulp, never 1
    EXPECT_TRUE(std::isnan(fract(std::numeric_limits<float>::quiet_NaN())));

    EXPECT_EQ(triangleWave(0.0f), 0.0f);
    EXPECT_EQ(triangleWave(0.25f), 0.5f);
    EXPECT_EQ(triangleWave(0.5f), 1.0f);
    EXPECT_EQ(triangleWave(0.75f), 0.5f);
    EXPECT_EQ(triangleWave(-0.25f), 0.5f);
    EXPECT_EQ(triangleWave(7.5f), 1.0f);
    EXPECT_EQ(triangleWave(7.125f), 0.25f);
    EXPECT_EQ(triangleWaveSlope(0.25f), 2.0f);
    EXPECT_EQ(triangleWaveSlope(0.75f), -2.0f);

    EXPECT_NEAR(cycloidal(0.25f), 1.0f, 1e-6f);
    EXPECT_NEAR(cycloidal(0.75f), -1.0f, 1e-6f);
    EXPECT_NEAR(cycloidal(-0.25f), -1.0f, 1e-6f);
    EXPECT_NEAR(cycloidal(1000.5f), 0.0f, 1e-6f);
    EXPECT_NEAR(cycloidalSlope(0.0f), float(kTwoPi), 1e-5f);
    EXPECT_NEAR(cycloidalSlope(0.5f), -float(kTwoPi), 1e-5f);
}

// ---- marble ----

MarbleParams marbleParams(float turbulence) {
    MarbleParams params;
    params.seed = 77;
    params.turbulence = turbulence;
    return params;
}

TEST(MarblePattern, WithoutTurbulenceIsTheTriangleWaveOfTheRadius) {
    const MarblePattern marble(marbleParams(0.0f));
    // |p| = 0.5, 1.125, 2, 5, 0.25, 0: triangleWave = 1, 0.25, 0, 0, 0.5, 0.
    EXPECT_EQ(marble.value(Vec3(0, 0, 0.5f)), 1.0f);
    EXPECT_EQ(marble.value(Vec3(0, 0, -1.125f)), 0.25f);
    EXPECT_EQ(marble.value(Vec3(0, 2, 0)), 0.0f);
    EXPECT_NEAR(marble.value(Vec3(0, 3, 4)), 0.0f, 1e-6f);
    EXPECT_NEAR(marble.value(Vec3(0.3f, 0.4f, 0)), 1.0f, 1e-6f);
    EXPECT_NEAR(marble.value(Vec3(0.15f, 0, 0.2f)), 0.5f, 1e-6f);
    EXPECT_EQ(marble.value(Vec3(0, 0, 0)), 0.0f);
    for (const Vec3& p : pointsInBox(1, 200, Vec3(-5, -5, -5), 10)) {
        const double radius = length(Vec3d(p));
        EXPECT_NEAR(marble.value(p), triangleWave(radius), 1e-7);
        // ∇ = triangleWave′(|p|)·p/|p|: radial, magnitude 2.
        const Vec3 g = marble.gradient(p);
        EXPECT_NEAR(length(g), 2.0f, 1e-5f);
        if (distanceToGrid(radius, 0.5) > 1e-6) {
            EXPECT_NEAR(dot(g, p) / length(p), triangleWaveSlope(radius), 1e-5);
        }
    }
}

TEST(MarblePattern, FollowsTheDocumentedFormula) {
    // r = fbm(p), r₂ = fbm(p + o); x′ = x + T·sin 2π(x + r); y′ = y + T·sin 2π(y + r₂); z′ = z.
    const MarbleParams params = marbleParams(0.8f);
    const MarblePattern marble(params);
    const Fbm fbm(PerlinNoise(params.seed, params.interpolation), params.fbm);
    // r₂ = fbm(p + o) through Fbm::shifted, which equals fbm(p + o) (noise_test.cpp) without
    // the rounding of p + o in float.
    const Fbm fbmAtOffset = fbm.shifted(params.offset);
    for (const Vec3& p : pointsInBox(2, 500, Vec3(-3, -3, -3), 6)) {
        const double r = fbm.value(p), r2 = fbmAtOffset.value(p);
        const double x = p.x + params.turbulence * std::sin(kTwoPi * (p.x + r));
        const double y = p.y + params.turbulence * std::sin(kTwoPi * (p.y + r2));
        const double radius = std::sqrt(x * x + y * y + double(p.z) * p.z);
        const double f = radius - std::floor(radius);
        const double expected = 2 * std::min(f, 1 - f);
        // float evaluation of sin and the radius: a few 1e-6 in the value's [0,1] scale.
        EXPECT_NEAR(marble.value(p), expected, 2e-5) << p.x << " " << p.y << " " << p.z;
    }
}

TEST(MarblePattern, RangeAndDeterminism) {
    const MarblePattern a(marbleParams(1.5f)), b(marbleParams(1.5f));
    MarbleParams otherSeed = marbleParams(1.5f);
    otherSeed.seed = 78;
    const MarblePattern c(otherSeed);
    int differ = 0;
    for (const Vec3& p : pointsInBox(3, 2000, Vec3(-10, -10, -10), 20)) {
        const float v = a.value(p);
        EXPECT_GE(v, 0.0f);
        EXPECT_LE(v, 1.0f);
        EXPECT_EQ(v, b.value(p));
        differ += v != c.value(p);
    }
    EXPECT_GT(differ, 1900);
}

TEST(MarblePattern, GradientMatchesFiniteDifferencesAwayFromCrests) {
    // triangleWave has kinks where |p′| is a multiple of ½, where the value is 0 or 1: skip
    // points whose value is within 3h·|∇value| of either, which the stencil could cross.
    const float h = 2e-3f;
    const MarblePattern marble(marbleParams(0.5f));
    const auto f = [&](const Vec3& q) { return marble.value(q); };
    int tested = 0;
    for (const Vec3& p : pointsInBox(4, 1000, Vec3(-2, -2, -2), 4)) {
        const float v = marble.value(p);
        const Vec3 g = marble.gradient(p);
        const float margin = 3 * h * length(g);
        if (v < margin || v > 1 - margin) continue;
        ASSERT_TRUE(gradientsAgree(g, richardsonDifference(f, p, h)))
            << "at (" << p.x << ", " << p.y << ", " << p.z << ")";
        ++tested;
    }
    EXPECT_GT(tested, 800);
    EXPECT_EQ(MarblePattern(marbleParams(0.0f)).gradient(Vec3()), Vec3());  // the centre: no direction
}

TEST(MarblePattern, ValidatesItsParameters) {
    EXPECT_EQ(validateMarble(MarbleParams()), "");
    MarbleParams negative;
    negative.turbulence = -1;
    EXPECT_NE(validateMarble(negative), "");
    EXPECT_THROW(MarblePattern{negative}, Error);
    MarbleParams badOffset;
    badOffset.offset.y = std::numeric_limits<float>::infinity();
    EXPECT_NE(validateMarble(badOffset), "");
    MarbleParams badFbm;
    badFbm.fbm.octaves = 0;
    EXPECT_NE(validateMarble(badFbm), "");
    EXPECT_THROW(MarblePattern{badFbm}, Error);
}

// ---- wood ----

WoodParams woodParams(float ringFrequency, float turbulence) {
    WoodParams params;
    params.seed = 5;
    params.ringFrequency = ringFrequency;
    params.turbulence = turbulence;
    return params;
}

TEST(WoodPattern, WithoutTurbulenceIsTheSawtoothOfTheRadius) {
    // value = fract(F·√(x² + y²)), independent of z.
    const WoodPattern wood(woodParams(0.625f, 0.0f));
    EXPECT_EQ(wood.value(Vec3(3, 4, 0)), 0.125f);       // ρ = 5:  fract(3.125)
    EXPECT_EQ(wood.value(Vec3(3, 4, -17.5f)), 0.125f);  // any z
    EXPECT_EQ(wood.value(Vec3(0, -2, 1)), 0.25f);       // ρ = 2:  fract(1.25)
    EXPECT_EQ(wood.value(Vec3(0.8f, 0, 0)), 0.5f);      // ρ = 0.8: 0.5
    EXPECT_EQ(wood.value(Vec3(0, 0, 3)), 0.0f);         // on the axis
    const WoodParams four = woodParams(4.0f, 0.0f);
    const WoodPattern woodFour(four);
    EXPECT_NEAR(woodFour.value(Vec3(0.6f, 0.8f, 2)), 0.0f, 1e-6f);  // ρ = 1 (rounded): 4 rings exactly
    EXPECT_EQ(woodFour.value(Vec3(0, 0.375f, 0)), 0.5f);             // 1.5 rings
    for (const Vec3& p : pointsInBox(5, 200, Vec3(-5, -5, -5), 10)) {
        const float rho = std::hypot(p.x, p.y);
        const double phase = 4.0 * std::hypot(double(p.x), double(p.y));
        if (distanceToGrid(phase, 1.0) > 1e-6) {
            EXPECT_NEAR(woodFour.value(p), fract(phase), 1e-7);
        }
        // ∇ = F·(x, y, 0)/ρ
        const Vec3 g = woodFour.gradient(p);
        EXPECT_NEAR(g.x, 4.0f * p.x / rho, 1e-5f);
        EXPECT_NEAR(g.y, 4.0f * p.y / rho, 1e-5f);
        EXPECT_EQ(g.z, 0.0f);
    }
    EXPECT_EQ(woodFour.gradient(Vec3(0, 0, 1)), Vec3());
}

TEST(WoodPattern, FollowsTheDocumentedFormula) {
    const WoodParams params = woodParams(3.0f, 0.4f);
    const WoodPattern wood(params);
    const Fbm fbm(PerlinNoise(params.seed, params.interpolation), params.fbm);
    for (const Vec3& p : pointsInBox(6, 500, Vec3(-3, -3, -3), 6)) {
        const double phase = 3.0 * std::hypot(double(p.x), double(p.y)) + 0.4 * double(fbm.value(p));
        const double expected = phase - std::floor(phase);
        if (distanceToGrid(phase, 1.0) < 1e-5) continue;  // a ring boundary: either side is right
        EXPECT_NEAR(wood.value(p), expected, 1e-5);
        EXPECT_GE(wood.value(p), 0.0f);
        EXPECT_LT(wood.value(p), 1.0f);
    }
}

TEST(WoodPattern, GradientMatchesFiniteDifferencesAwayFromRingBoundaries) {
    // The value jumps by −1 at ring boundaries (value 0 / 1) and ρ has a cone point on the
    // axis: skip points the stencil could carry across either.
    const float h = 2e-3f;
    const WoodPattern wood(woodParams(3.0f, 0.4f));
    const auto f = [&](const Vec3& q) { return wood.value(q); };
    int tested = 0;
    for (const Vec3& p : pointsInBox(7, 1000, Vec3(-2, -2, -2), 4)) {
        const float v = wood.value(p);
        const Vec3 g = wood.gradient(p);
        const float margin = 3 * h * length(g);
        if (v < margin || v > 1 - margin || std::hypot(p.x, p.y) < 10 * h) continue;
        ASSERT_TRUE(gradientsAgree(g, richardsonDifference(f, p, h)))
            << "at (" << p.x << ", " << p.y << ", " << p.z << ")";
        ++tested;
    }
    EXPECT_GT(tested, 900);
}

TEST(WoodPattern, ValidatesItsParameters) {
    EXPECT_EQ(validateWood(WoodParams()), "");
    EXPECT_NE(validateWood(woodParams(0.0f, 0.1f)), "");
    EXPECT_NE(validateWood(woodParams(std::numeric_limits<float>::infinity(), 0.1f)), "");
    EXPECT_NE(validateWood(woodParams(4.0f, -0.1f)), "");
    EXPECT_THROW(WoodPattern{woodParams(-1.0f, 0.1f)}, Error);
}

// ---- checker ----

TEST(CheckerPattern, ParityOfTheUnitCell) {
    const CheckerPattern checker;
    struct Case {
        Vec3 p;
        float expected;
    };
    const Case cases[] = {
        {{0.5f, 0.5f, 0.5f}, 0},     {{1.5f, 0.5f, 0.5f}, 1},   {{1.5f, 1.5f, 0.5f}, 0},
        {{1.5f, 1.5f, 1.5f}, 1},     {{-0.5f, 0.5f, 0.5f}, 1},  {{-0.5f, -0.5f, 0.5f}, 0},
        {{-0.5f, -0.5f, -0.5f}, 1},  {{0, 0, 0}, 0},            {{1, 0, 0}, 1},  // faces belong to the upper cell
        {{-1e-7f, 0, 0}, 1},         {{2.99f, -4.01f, 7}, 0},   {{8388609.0f, 0.5f, 0.5f}, 1},  // 2^23 + 1, odd
        {{1e20f, 0.5f, 0.5f}, 0},    {{-3e38f, 0.5f, 0.5f}, 0},
    };
    for (const Case& c : cases) EXPECT_EQ(checker.value(c.p), c.expected) << c.p.x << " " << c.p.y << " " << c.p.z;
    EXPECT_EQ(checker.value(Vec3(std::numeric_limits<float>::quiet_NaN(), 0.5f, 0.5f)), 0.0f);
    // Every step across a face flips the value.
    for (const Vec3& p : pointsInBox(8, 200, Vec3(-20, -20, -20), 40)) {
        EXPECT_EQ(checker.value(p) + checker.value(p + Vec3(1, 0, 0)), 1.0f);
        EXPECT_EQ(checker.value(p) + checker.value(p + Vec3(0, 0, -1)), 1.0f);
    }
}

// ---- noise pattern ----

TEST(NoisePattern, IsFbmOrTurbulence) {
    NoisePatternParams params;
    params.seed = 9;
    params.fbm = {5, 0.6f, 2.0f, 0.9f};
    const NoisePattern plain(params);
    params.turbulence = true;
    const NoisePattern turbulent(params);
    const Fbm fbm(PerlinNoise(9), {5, 0.6f, 2.0f, 0.9f});
    for (const Vec3& p : pointsInBox(9, 300, Vec3(-4, -4, -4), 8)) {
        EXPECT_EQ(plain.value(p), fbm.value(p));
        EXPECT_EQ(plain.gradient(p), fbm.gradient(p));
        EXPECT_EQ(turbulent.value(p), fbm.turbulence(p));
        EXPECT_EQ(turbulent.gradient(p), fbm.turbulenceGradient(p));
        EXPECT_LE(std::abs(plain.value(p)), plain.bound());
        EXPECT_GE(turbulent.value(p), 0.0f);
    }
    NoisePatternParams bad;
    bad.fbm.persistence = 2;
    EXPECT_NE(validateNoisePattern(bad), "");
    EXPECT_THROW(NoisePattern{bad}, Error);
}

TEST(Patterns, EvaluateThroughTheBaseClass) {
    std::vector<std::unique_ptr<Pattern>> patterns;
    patterns.push_back(std::make_unique<NoisePattern>(NoisePatternParams()));
    patterns.push_back(std::make_unique<MarblePattern>(MarbleParams()));
    patterns.push_back(std::make_unique<WoodPattern>(WoodParams()));
    patterns.push_back(std::make_unique<CheckerPattern>());
    for (const auto& pattern : patterns) EXPECT_TRUE(std::isfinite(pattern->value(Vec3(0.3f, -1.7f, 2.2f))));
    // Noise, marble and wood have analytic gradients, given through the base class too; the
    // checker (a step function) has none.
    const Vec3 p(0.3f, -1.7f, 2.2f);
    EXPECT_EQ(patterns[0]->gradient(p), static_cast<const NoisePattern&>(*patterns[0]).gradient(p));
    EXPECT_EQ(patterns[1]->gradient(p), static_cast<const MarblePattern&>(*patterns[1]).gradient(p));
    EXPECT_EQ(patterns[2]->gradient(p), static_cast<const WoodPattern&>(*patterns[2]).gradient(p));
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(patterns[size_t(i)]->hasGradient());
    EXPECT_FALSE(patterns[3]->hasGradient());
}

// ---- colour ramp ----

TEST(ColorRamp, EndpointsMidpointsAndClamping) {
    const Color red(1, 0, 0), green(0, 1, 0), blue(0, 0, 1);
    const ColorRamp one({red});
    EXPECT_EQ(one.at(0.0f), red);
    EXPECT_EQ(one.at(0.7f), red);

    const ColorRamp two({red, blue});
    EXPECT_EQ(two.at(0.0f), red);
    EXPECT_EQ(two.at(1.0f), blue);
    EXPECT_EQ(two.at(0.5f), Color(0.5f, 0, 0.5f));
    EXPECT_EQ(two.at(0.25f), Color(0.75f, 0, 0.25f));

    const ColorRamp three({red, green, blue});
    EXPECT_EQ(three.at(0.0f), red);
    EXPECT_EQ(three.at(0.5f), green);
    EXPECT_EQ(three.at(1.0f), blue);
    EXPECT_EQ(three.at(0.25f), Color(0.5f, 0.5f, 0));
    EXPECT_EQ(three.at(0.75f), Color(0, 0.5f, 0.5f));

    EXPECT_EQ(three.at(-3.0f), red);
    EXPECT_EQ(three.at(1.5f), blue);
    EXPECT_EQ(three.at(std::numeric_limits<float>::quiet_NaN()), red);
    EXPECT_EQ(three.at(std::numeric_limits<float>::infinity()), blue);
    EXPECT_EQ(three.at(-std::numeric_limits<float>::infinity()), red);

    // Continuous and within the hull of its neighbours just below the last colour.
    const Color nearEnd = three.at(std::nextafter(1.0f, 0.0f));
    EXPECT_NEAR(nearEnd.b, 1.0f, 1e-6f);
    EXPECT_NEAR(nearEnd.g, 0.0f, 1e-6f);

    EXPECT_THROW(ColorRamp(std::vector<Color>{}), Error);
}

}  // namespace
}  // namespace penumbra
