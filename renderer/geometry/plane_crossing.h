// Whether a ray really reaches the plane of a flat primitive ahead of its origin, decided in
// double precision from the float inputs: the plane through v0, v1, v2 with N = (v1 − v0) ×
// (v2 − v0), the origin's side s = (o − v0)·N and the direction's k = d·N; the ray meets the
// plane at t = −s/k, ahead of o exactly when s and k have opposite signs. The differences of
// floats and their products are exact or within 2⁻⁵³ of it in double, so the sign is that of the
// exact value for any origin farther from the plane than ~1e-16 of the primitive's size — far
// inside the float rounding of any point a ray is spawned at. For a ray spawned next to a
// primitive that shares an edge with the one it leaves, this is what float tests of that
// neighbour get wrong by their rounding (tests/render/self_intersection_test.cpp).
#pragma once

#include "math/vec3.h"

namespace penumbra {

inline bool reachesPlaneAhead(const Vec3& o, const Vec3& d, const Vec3& v0, const Vec3& v1, const Vec3& v2) {
    const Vec3d a(v0);
    const Vec3d n = cross(Vec3d(v1) - a, Vec3d(v2) - a);
    const double s = dot(Vec3d(o) - a, n), k = dot(Vec3d(d), n);
    return (s < 0 && k > 0) || (s > 0 && k < 0);
}

}  // namespace penumbra
