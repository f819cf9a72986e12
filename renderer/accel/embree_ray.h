// Conversions between our rays and boxes and Embree's structures, shared by Accel and the
// user-geometry adapters. Internal to accel/.
#pragma once

#include <embree3/rtcore.h>

#include <cfloat>

#include "geometry/bounds.h"
#include "geometry/ray.h"
#include "math/float_error.h"

namespace penumbra {

// Embree's depth test is closed, tnear ≤ t ≤ tfar; our rays are open at tMin. The difference
// is not academic: a ray spawned on an axis-aligned plane starts exactly on it, Embree finds
// its own primitive at t = 0, and the spawned-ray filter (accel.cpp) had to drop that hit for
// 70 % of the shadow rays of scenes/cones.json — one filter call each. So Embree gets the
// least float above tMin, and at least the least normal float: denormals are flushed to zero
// while tracing (core/fpu.h), which would make the smallest of them 0 again.
inline float embreeTnear(float tMin) { return tMin > 0 ? nextFloatUp(tMin) : FLT_MIN; }

inline void fillRay(const Ray& ray, unsigned mask, RTCRay& r) {
    r.org_x = ray.o.x;
    r.org_y = ray.o.y;
    r.org_z = ray.o.z;
    r.dir_x = ray.d.x;
    r.dir_y = ray.d.y;
    r.dir_z = ray.d.z;
    r.tnear = embreeTnear(ray.tMin);
    r.tfar = ray.tMax;
    r.time = 0;
    r.mask = mask;
    r.id = 0;
    r.flags = 0;
}

// Lane i of a packet of width N.
inline Ray rayOf(RTCRayN* rays, unsigned N, unsigned i) {
    Ray ray;
    ray.o = {RTCRayN_org_x(rays, N, i), RTCRayN_org_y(rays, N, i), RTCRayN_org_z(rays, N, i)};
    ray.d = {RTCRayN_dir_x(rays, N, i), RTCRayN_dir_y(rays, N, i), RTCRayN_dir_z(rays, N, i)};
    ray.tMin = RTCRayN_tnear(rays, N, i);
    ray.tMax = RTCRayN_tfar(rays, N, i);
    return ray;
}

inline void writeBounds(const Bounds3& box, RTCBounds& out) {
    out.lower_x = box.lo.x;
    out.lower_y = box.lo.y;
    out.lower_z = box.lo.z;
    out.upper_x = box.hi.x;
    out.upper_y = box.hi.y;
    out.upper_z = box.hi.z;
}

}  // namespace penumbra
