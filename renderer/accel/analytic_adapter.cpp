#include "accel/analytic_adapter.h"

#include <limits>

namespace penumbra {

namespace {

const AnalyticGeometry& geometryOf(void* user) { return *static_cast<const AnalyticGeometry*>(user); }

Ray rayOf(RTCRayN* rays, unsigned N, unsigned i) {
    Ray ray;
    ray.o = {RTCRayN_org_x(rays, N, i), RTCRayN_org_y(rays, N, i), RTCRayN_org_z(rays, N, i)};
    ray.d = {RTCRayN_dir_x(rays, N, i), RTCRayN_dir_y(rays, N, i), RTCRayN_dir_z(rays, N, i)};
    ray.tMin = RTCRayN_tnear(rays, N, i);
    ray.tMax = RTCRayN_tfar(rays, N, i);
    return ray;
}

}  // namespace

void AnalyticAdapter::bounds(const RTCBoundsFunctionArguments* args) {
    const Bounds3 box = geometryOf(args->geometryUserPtr).bounds(args->primID);
    args->bounds_o->lower_x = box.lo.x;
    args->bounds_o->lower_y = box.lo.y;
    args->bounds_o->lower_z = box.lo.z;
    args->bounds_o->upper_x = box.hi.x;
    args->bounds_o->upper_y = box.hi.y;
    args->bounds_o->upper_z = box.hi.z;
}

void AnalyticAdapter::intersect(const RTCIntersectFunctionNArguments* args) {
    const AnalyticGeometry& geometry = geometryOf(args->geometryUserPtr);
    RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        ShapeHit hit;
        if (!geometry.intersect(args->primID, rayOf(rays, args->N, i), hit)) continue;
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

void AnalyticAdapter::occluded(const RTCOccludedFunctionNArguments* args) {
    const AnalyticGeometry& geometry = geometryOf(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        if (geometry.occluded(args->primID, rayOf(args->ray, args->N, i)))
            RTCRayN_tfar(args->ray, args->N, i) = -std::numeric_limits<float>::infinity();
    }
}

}  // namespace penumbra
