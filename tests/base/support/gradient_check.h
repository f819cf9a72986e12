// Sample points and numeric gradients shared by the texture tests (noise_test, patterns_test).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "math/hash.h"
#include "math/vec3.h"

namespace penumbra::test {

// Uniform points in the box [lo, lo + size)³, a pure function of `key`.
inline std::vector<Vec3> pointsInBox(uint64_t key, int count, const Vec3& lo, float size) {
    SampleStream stream(key);
    std::vector<Vec3> points(static_cast<size_t>(count));
    for (Vec3& p : points) {
        const float x = stream.next(), y = stream.next(), z = stream.next();
        p = lo + Vec3(x, y, z) * size;
    }
    return points;
}

// Central difference along each axis with step h; the step actually taken, (p + h) − (p − h)
// in float, is what we divide by, so rounding of the sample points does not bias the result.
template <typename F>
Vec3 centralDifference(const F& f, const Vec3& p, float h) {
    Vec3 d;
    for (size_t a = 0; a < 3; ++a) {
        Vec3 pPlus = p, pMinus = p;
        pPlus[a] += h;
        pMinus[a] -= h;
        d[a] = float((double(f(pPlus)) - double(f(pMinus))) / double(pPlus[a] - pMinus[a]));
    }
    return d;
}

// |analytic − numeric| < 1e-3·max(|analytic|, minScale): relative where the gradient is at
// least minScale, absolute (1e-3·minScale) below it.
inline ::testing::AssertionResult gradientsAgreeAbove(const Vec3& analytic, const Vec3& numeric, double minScale) {
    const double error = length(Vec3d(analytic) - Vec3d(numeric));
    const double scale = std::max(double(length(analytic)), minScale);
    if (error < 1e-3 * scale) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "analytic (" << analytic.x << ", " << analytic.y << ", " << analytic.z
                                         << ") vs numeric (" << numeric.x << ", " << numeric.y << ", " << numeric.z
                                         << "): error " << error << " > 1e-3 · " << scale;
}

}  // namespace penumbra::test
