// Material: how a surface scatters light. The integrator asks a material for its BRDF value
// f(wo, wi) (sr⁻¹) in the shading frame given by the hit's shading normal, and for its albedo
// (the AOV). Directions point away from the surface and are unit length.
// New materials derive from this class, live in their own file in materials/, and get a
// parser entry in scene/registry.cpp.
#pragma once

#include "geometry/surface_hit.h"
#include "math/color.h"

namespace penumbra {

class Material {
  public:
    virtual ~Material() = default;
    virtual Color brdf(const SurfaceHit& hit, const Vec3& wo, const Vec3& wi) const = 0;
    virtual Color albedo(const SurfaceHit& hit) const = 0;
};

}  // namespace penumbra
