#include "accel/instance_adapter.h"

#include <limits>

#include "accel/embree_ray.h"

namespace penumbra {

namespace {

const InstanceBinding& bindingOf(void* user) { return *static_cast<const InstanceBinding*>(user); }

}  // namespace

void InstanceAdapter::bounds(const RTCBoundsFunctionArguments* args) {
    writeBounds(bindingOf(args->geometryUserPtr).set->bounds(args->primID), *args->bounds_o);
}

void InstanceAdapter::intersect(const RTCIntersectFunctionNArguments* args) {
    const InstanceBinding& b = bindingOf(args->geometryUserPtr);
    const Placement& placement = b.set->placement(args->primID);
    RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        RTCRayHit inner;
        fillRay(placement.objectRay(rayOf(rays, args->N, i)), RTCRayN_mask(rays, args->N, i), inner.ray);
        inner.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        args->context->instID[0] = b.firstNumber + args->primID;
        rtcIntersect1(b.prototype, args->context, &inner);
        args->context->instID[0] = RTC_INVALID_GEOMETRY_ID;
        if (inner.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
        RTCRayN_tfar(rays, args->N, i) = inner.ray.tfar;
        RTCHitN_Ng_x(hits, args->N, i) = inner.hit.Ng_x;  // object space, as the kinds expect it back
        RTCHitN_Ng_y(hits, args->N, i) = inner.hit.Ng_y;
        RTCHitN_Ng_z(hits, args->N, i) = inner.hit.Ng_z;
        RTCHitN_u(hits, args->N, i) = inner.hit.u;
        RTCHitN_v(hits, args->N, i) = inner.hit.v;
        RTCHitN_primID(hits, args->N, i) = inner.hit.primID;
        RTCHitN_geomID(hits, args->N, i) = inner.hit.geomID;
        RTCHitN_instID(hits, args->N, i, 0) = inner.hit.instID[0];
    }
}

void InstanceAdapter::occluded(const RTCOccludedFunctionNArguments* args) {
    const InstanceBinding& b = bindingOf(args->geometryUserPtr);
    const Placement& placement = b.set->placement(args->primID);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        RTCRay inner;
        fillRay(placement.objectRay(rayOf(args->ray, args->N, i)), RTCRayN_mask(args->ray, args->N, i), inner);
        args->context->instID[0] = b.firstNumber + args->primID;  // for the spawned-ray filter's hits
        rtcOccluded1(b.prototype, args->context, &inner);
        args->context->instID[0] = RTC_INVALID_GEOMETRY_ID;
        if (inner.tfar == -std::numeric_limits<float>::infinity())
            RTCRayN_tfar(args->ray, args->N, i) = -std::numeric_limits<float>::infinity();
    }
}

}  // namespace penumbra
