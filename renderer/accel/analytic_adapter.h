// The one adapter from analytic geometry (geometry/geometry.h: AnalyticGeometry, whose kinds
// are pure maths without Embree) to Embree 3 user geometry. One RTCGeometry per analytic set:
// the user pointer is its AnalyticBinding (the AnalyticGeometry and the WorkCounters slot its
// primitive tests are counted in), primID its primitive. The callbacks follow Embree's
// contract: any packet width N, only lanes with valid[i] == -1, the hit written (tfar, Ng, u, v,
// primID, geomID, instID) only when the shape accepts a t inside (tnear, tfar), nothing thrown
// (the shape code is noexcept arithmetic). Internal to accel/.
#pragma once

#include <embree3/rtcore.h>

#include "geometry/geometry.h"

namespace penumbra {

struct AnalyticBinding {
    const AnalyticGeometry* geometry;
    int kindSlot;
};

struct AnalyticAdapter {
    static void bounds(const RTCBoundsFunctionArguments* args);
    static void intersect(const RTCIntersectFunctionNArguments* args);
    static void occluded(const RTCOccludedFunctionNArguments* args);
};

}  // namespace penumbra
