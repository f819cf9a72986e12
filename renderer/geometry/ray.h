// Ray: origin o, direction d (not necessarily unit), valid parameter range (tMin, tMax).
// A point on the ray is o + t·d; t is in units of |d|. `leaving` names the primitive a spawned
// ray starts on (SurfaceHit::spawnRay), none for camera rays: a flat primitive cannot be met
// again by a ray that leaves it, so the tracer skips hits on it (accel/accel.h).
#pragma once

#include <cstdint>
#include <limits>

#include "math/vec3.h"

namespace penumbra {

// One primitive of the scene: its geometry set's tracer id, its index in the set and the
// tracer's number of the instance it is in (HitRecord's geomID, primID, instID; instID ~0 for
// geometry placed directly); geomID ~0 for none.
struct PrimitiveRef {
    static constexpr uint32_t kNone = ~0u;
    uint32_t geomID = kNone;
    uint32_t primID = kNone;
    uint32_t instID = kNone;

    bool isNone() const { return geomID == kNone; }
};

struct Ray {
    Vec3 o;
    Vec3 d;
    float tMin = 0.0f;
    float tMax = std::numeric_limits<float>::infinity();
    PrimitiveRef leaving{};

    Vec3 at(float t) const { return o + d * t; }
};

}  // namespace penumbra
