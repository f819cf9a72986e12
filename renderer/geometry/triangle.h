// Triangle hit reconstruction from Embree's barycentrics: the hit point is rebuilt as
// b0·p0 + b1·p1 + b2·p2 (b1 = u, b2 = v), which is far more accurate than o + t·d for a
// distant ray. Its error bound is pbrt's gamma(7)·Σ|bᵢ·pᵢ| (pbrt-v4 §6.8.4), widened to the
// isotropic bound of geometry/planar_error.h that Embree's own re-test needs.
#pragma once

#include <algorithm>

#include "geometry/planar_error.h"
#include "math/float_error.h"
#include "math/vec3.h"

namespace penumbra {

struct TrianglePoint {
    Vec3 p;
    Vec3 pError;
};

inline TrianglePoint reconstructTrianglePoint(const Vec3& p0, const Vec3& p1, const Vec3& p2, float u, float v) {
    const float b0 = 1.0f - u - v;
    const Vec3 a = p0 * b0, b = p1 * u, c = p2 * v;
    const float scale = std::max({maxComponent(abs(p0)), maxComponent(abs(p1)), maxComponent(abs(p2))});
    return {a + b + c, max((abs(a) + abs(b) + abs(c)) * gamma(7), planarPrimitiveError(scale))};
}

}  // namespace penumbra
