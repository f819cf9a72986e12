// Pattern: a procedural scalar field f(p) over 3D texture space (unitless p), the building
// block of every procedural texture. Textures map a pattern's value to a colour (a ramp of
// colours) or to a scalar (bump height, a coefficient). Patterns are immutable after
// construction, hold no global state, and are safe to evaluate from any thread.
// New patterns derive from this class in their own file in textures/ and get a parser entry
// in scene/registry.cpp.
#pragma once

#include "math/vec3.h"

namespace penumbra {

class Pattern {
  public:
    virtual ~Pattern() = default;
    virtual float value(const Vec3& p) const = 0;
};

}  // namespace penumbra
