// The adapter from an InstanceSet (geometry/instance_set.h) to Embree 3: one user geometry per
// set whose primitives are its instances — Embree's own "instancing through user geometry"
// scheme. A ray reaching an instance's box is taken into object space (Placement::objectRay)
// and traced through the prototype's Embree scene with the intersection context's instID set to
// the instance's number, which every intersector copies into the hit. Chosen over one
// RTC_GEOMETRY_TYPE_INSTANCE per instance by measurement (tools/instancing_bench.sh,
// tools/reports/instancing.md): at 10⁶ instances Embree's native ones take 380 resident bytes
// each against 174, at the same build and tracing speed within noise. Internal to accel/.
#pragma once

#include <embree3/rtcore.h>

#include <cstdint>

#include "geometry/instance_set.h"

namespace penumbra {

// The user data of one set's Embree geometry.
struct InstanceBinding {
    const InstanceSet* set = nullptr;
    RTCScene prototype = nullptr;  // the prototype's scene, committed
    uint32_t firstNumber = 0;      // the number of the set's instance 0; instance i is firstNumber + i
};

struct InstanceAdapter {
    static void bounds(const RTCBoundsFunctionArguments* args);
    static void intersect(const RTCIntersectFunctionNArguments* args);
    static void occluded(const RTCOccludedFunctionNArguments* args);
};

}  // namespace penumbra
