// Pattern: a procedural scalar field f(p) over 3D texture space (unitless p), the building
// block of every procedural texture. Textures map a pattern's value to a colour (a ramp of
// colours) or to a scalar (bump height, a coefficient). Patterns are immutable after
// construction, hold no global state, and are safe to evaluate from any thread.
// A pattern with an analytic gradient ∇f (noise, fBm, marble, wood) says so (hasGradient) and
// gives it; bump mapping uses it, and differentiates value() numerically for the others (the
// checker, a step function, has none).
// New patterns derive from this class in their own file in textures/ and get a parser entry
// in scene/registry.cpp.
#pragma once

#include "core/check.h"
#include "math/vec3.h"

namespace penumbra {

class Pattern {
  public:
    virtual ~Pattern() = default;
    virtual float value(const Vec3& p) const = 0;
    virtual bool hasGradient() const { return false; }
    // ∇f(p) in texture space; called only where hasGradient().
    virtual Vec3 gradient(const Vec3& p) const {
        CHECK(hasGradient());
        return Vec3();
    }
};

}  // namespace penumbra
