#include "accel/analytic_adapter.h"

#include <limits>

#include "accel/embree_ray.h"
#include "core/work_counters.h"

namespace penumbra {

namespace {

const AnalyticBinding& bindingOf(void* user) { return *static_cast<const AnalyticBinding*>(user); }
const AnalyticGeometry& geometryOf(void* user) { return *bindingOf(user).geometry; }

uint64_t validLanes(const int* valid, unsigned N) {
    uint64_t n = 0;
    for (unsigned i = 0; i < N; ++i) n += valid[i] == -1;
    return n;
}

}  // namespace

void AnalyticAdapter::bounds(const RTCBoundsFunctionArguments* args) {
    writeBounds(geometryOf(args->geometryUserPtr).bounds(args->primID), *args->bounds_o);
}

void AnalyticAdapter::intersect(const RTCIntersectFunctionNArguments* args) {
    const AnalyticGeometry& geometry = geometryOf(args->geometryUserPtr);
    RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
    countPrimitiveTests(bindingOf(args->geometryUserPtr).kindSlot, validLanes(args->valid, args->N));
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
    countPrimitiveTests(bindingOf(args->geometryUserPtr).kindSlot, validLanes(args->valid, args->N));
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        if (geometry.occluded(args->primID, rayOf(args->ray, args->N, i)))
            RTCRayN_tfar(args->ray, args->N, i) = -std::numeric_limits<float>::infinity();
    }
}

}  // namespace penumbra
