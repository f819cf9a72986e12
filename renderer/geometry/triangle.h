// Triangle hit reconstruction from Embree's barycentrics: the hit point is rebuilt as
// p0 + (u·(p1 − p0) + v·(p2 − p0)) (b1 = u, b2 = v), far more accurate than o + t·d for a distant
// ray, and exact in any coordinate the three vertices share (a floor's height). Its error bound
// per axis is that of the formula (pbrt-v4 §6.8's method): γ(1)·|p| for the last sum and
// γ(4)·(|u·e1| + |v·e2|) for the edge terms — the plane's own coordinates, not the scene's largest.
// Errors in u and v themselves move the point within the plane, which a ray offset along the
// normal does not care about. That offset only has to put the origin on the right side of the
// triangle's plane; the hits a float re-test of this triangle or of a neighbour would still find
// are the tracer's to drop (accel/accel.h).
#pragma once

#include "math/float_error.h"
#include "math/vec3.h"

namespace penumbra {

struct TrianglePoint {
    Vec3 p;
    Vec3 pError;
};

inline TrianglePoint reconstructTrianglePoint(const Vec3& p0, const Vec3& p1, const Vec3& p2, float u, float v) {
    const Vec3 alongU = (p1 - p0) * u, alongV = (p2 - p0) * v;
    const Vec3 p = p0 + (alongU + alongV);
    return {p, abs(p) * gamma(1) + (abs(alongU) + abs(alongV)) * gamma(4)};
}

}  // namespace penumbra
