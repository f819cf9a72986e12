// ShadowRays: up to kMax shadow rays from one shading point, one array per component (the
// layout of Embree's ray packets, which Accel fills from it with straight copies). Ray i starts
// at o_i and runs over t ∈ (0, 1): t = 1 is its light sample o_i + d_i, and emitters never
// block shadow rays, so the segment is open at both ends. Every ray leaves the same primitive
// (the shading point's; Ray::leaving).
#pragma once

#include "geometry/ray.h"
#include "math/batch.h"

namespace penumbra {

struct ShadowRays {
    static constexpr int kMax = kSampleBatch;
    // Every lane holds a value, also past `count` (zero until first written): Accel copies
    // whole packets of lanes, a fixed number of straight copies. Aligned to 64 bytes, as every
    // packet's first lane then is (they start at multiples of 16 lanes): whole-vector loads.
    alignas(64) Vec3Batch o{};
    alignas(64) Vec3Batch d{};
    int count = 0;
    PrimitiveRef leaving;

    Ray operator[](int i) const {
        Ray ray;
        ray.o = o[i];
        ray.d = d[i];
        ray.tMin = 0;
        ray.tMax = 1;
        ray.leaving = leaving;
        return ray;
    }
};

}  // namespace penumbra
