// Ray: origin o, direction d (not necessarily unit), valid parameter range (tMin, tMax).
// A point on the ray is o + t·d; t is in units of |d|.
#pragma once

#include <limits>

#include "math/vec3.h"

namespace penumbra {

struct Ray {
    Vec3 o;
    Vec3 d;
    float tMin = 0.0f;
    float tMax = std::numeric_limits<float>::infinity();

    Vec3 at(float t) const { return o + d * t; }
};

}  // namespace penumbra
