// Material: how a surface scatters light, in two parts that the Whitted integrator treats
// differently:
//  - brdf(hit, wo, wi): the non-delta part (diffuse, glossy), in sr⁻¹, evaluated against
//    point and quad light samples for direct lighting;
//  - specular(hit, wo, lobes): the delta lobes (perfect mirror reflection, refraction), each a
//    direction and a weight (reflectance or transmittance, per channel) that the integrator
//    follows with a reflection or refraction ray.
// Directions are unit, point away from the surface; hit.ns faces wo. Materials say which parts
// they have (flags), so a scene without glass never traces a refraction ray and a mirror
// never traces shadow rays.
// New materials derive from this class in materials/<name>.h and get a parser entry in
// scene/registry.cpp.
#pragma once

#include <memory>

#include "geometry/surface_hit.h"
#include "math/color.h"
#include "textures/bump.h"

namespace penumbra {

struct SpecularLobe {
    Vec3 wi;
    Color weight;
    bool transmission = false;
};

class Material {
  public:
    virtual ~Material() = default;

    virtual bool hasBrdf() const { return true; }
    virtual Color brdf(const SurfaceHit& hit, const Vec3& wo, const Vec3& wi) const = 0;
    virtual Color albedo(const SurfaceHit& hit) const = 0;
    // Fills up to two lobes and returns how many.
    virtual int specular(const SurfaceHit& hit, const Vec3& wo, SpecularLobe lobes[2]) const { return 0; }
    // Beer–Lambert transmittance of a path of `distance` inside this material (glass only).
    virtual Color interiorTransmittance(float distance) const { return Color(1.0f); }

    // Bump mapping perturbs hit.ns before any of the above is asked; absent: no cost.
    void setBump(std::unique_ptr<BumpMap> bump) { bump_ = std::move(bump); }
    void applyBump(SurfaceHit& hit) const {
        if (bump_) bump_->apply(hit);
    }

  private:
    std::unique_ptr<BumpMap> bump_;
};

}  // namespace penumbra
