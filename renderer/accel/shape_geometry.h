// The one adapter from an analytic shape's pure maths (geometry/<shape>.h) to Embree 3 user
// geometry. One RTCGeometry holds every primitive of one shape type: the user pointer is the
// shape array, primID indexes it. The callbacks follow Embree's contract: any packet width N,
// only lanes with valid[i] == -1, the hit written (tfar, Ng, u, v, primID, geomID, instID)
// only when the shape accepts a t inside (tnear, tfar), and nothing thrown (the shape code is
// noexcept arithmetic). A Shape provides bounds(), intersect(ray, ShapeHit&) and occluded(ray).
// Included only by accel/accel.cpp.
#pragma once

#include <embree3/rtcore.h>

#include <limits>

#include "geometry/ray.h"
#include "geometry/shape_hit.h"

namespace penumbra {

template <typename Shape>
struct ShapeGeometry {
    static void bounds(const RTCBoundsFunctionArguments* args) {
        const Shape& shape = static_cast<const Shape*>(args->geometryUserPtr)[args->primID];
        const auto box = shape.bounds();
        args->bounds_o->lower_x = box.lo.x;
        args->bounds_o->lower_y = box.lo.y;
        args->bounds_o->lower_z = box.lo.z;
        args->bounds_o->upper_x = box.hi.x;
        args->bounds_o->upper_y = box.hi.y;
        args->bounds_o->upper_z = box.hi.z;
    }

    static Ray rayOf(RTCRayN* rays, unsigned N, unsigned i) {
        Ray ray;
        ray.o = {RTCRayN_org_x(rays, N, i), RTCRayN_org_y(rays, N, i), RTCRayN_org_z(rays, N, i)};
        ray.d = {RTCRayN_dir_x(rays, N, i), RTCRayN_dir_y(rays, N, i), RTCRayN_dir_z(rays, N, i)};
        ray.tMin = RTCRayN_tnear(rays, N, i);
        ray.tMax = RTCRayN_tfar(rays, N, i);
        return ray;
    }

    static void intersect(const RTCIntersectFunctionNArguments* args) {
        const Shape& shape = static_cast<const Shape*>(args->geometryUserPtr)[args->primID];
        RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
        RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
        for (unsigned i = 0; i < args->N; ++i) {
            if (args->valid[i] != -1) continue;
            ShapeHit hit;
            if (!shape.intersect(rayOf(rays, args->N, i), hit)) continue;
            RTCRayN_tfar(rays, args->N, i) = hit.t;
            RTCHitN_Ng_x(hits, args->N, i) = hit.ng.x;
            RTCHitN_Ng_y(hits, args->N, i) = hit.ng.y;
            RTCHitN_Ng_z(hits, args->N, i) = hit.ng.z;
            RTCHitN_u(hits, args->N, i) = hit.u;
            RTCHitN_v(hits, args->N, i) = hit.v;
            RTCHitN_primID(hits, args->N, i) = args->primID;
            RTCHitN_geomID(hits, args->N, i) = args->geomID;
            RTCHitN_instID(hits, args->N, i, 0) = args->context->instID[0];
        }
    }

    static void occluded(const RTCOccludedFunctionNArguments* args) {
        const Shape& shape = static_cast<const Shape*>(args->geometryUserPtr)[args->primID];
        for (unsigned i = 0; i < args->N; ++i) {
            if (args->valid[i] != -1) continue;
            if (shape.occluded(rayOf(args->ray, args->N, i)))
                RTCRayN_tfar(args->ray, args->N, i) = -std::numeric_limits<float>::infinity();
        }
    }
};

}  // namespace penumbra
