// Error bound for hit points on Embree's native planar primitives (triangles, quads).
// The reconstructed point itself is accurate (barycentric or parametric, a few ulps), but a
// ray spawned from it is tested again by Embree's watertight test, which evaluates edge
// functions and the plane distance relative to the ray origin: its rounding error scales
// with the largest vertex coordinate on *any* axis, so a point exactly on an axis-aligned
// plane (floor at y = 0) still needs an offset. The bound is therefore isotropic,
// gamma(16)·max|vertex coordinate|; tests/render/self_intersection_test.cpp measured zero
// self-hits down to gamma(8) and keeps a factor two of margin.
#pragma once

#include "math/float_error.h"
#include "math/vec3.h"

namespace penumbra {

constexpr int kPlanarErrorUlps = 16;

inline Vec3 planarPrimitiveError(float maxAbsCoordinate) {
    const float e = maxAbsCoordinate * gamma(kPlanarErrorUlps);
    return {e, e, e};
}

}  // namespace penumbra
