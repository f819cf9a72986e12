// Material: how a surface scatters light, in two parts that the Whitted integrator treats
// differently:
//  - brdf(hit): the non-delta part (diffuse, glossy; materials/brdf.h) resolved for this hit,
//    evaluated against point and quad light samples for direct lighting;
//  - specular(hit, wo, lobes): the delta lobes (perfect mirror reflection, refraction), each a
//    direction and a weight (reflectance or transmittance, per channel) that the integrator
//    follows with a reflection or refraction ray.
// Directions are unit, point away from the surface; hit.ns faces wo. A material without a
// non-delta part returns a black Brdf and takes no shadow rays; one without specular lobes
// never starts a reflection or refraction ray.
// New materials derive from this class in materials/<name>.h and get a parser entry in
// scene/registry.cpp.
#pragma once

#include <memory>

#include "geometry/surface_hit.h"
#include "materials/brdf.h"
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

    virtual Brdf brdf(const SurfaceHit& hit) const = 0;
    // The AOV's "albedo": the diffuse colour, or the specular tint of a purely specular material.
    virtual Color albedo(const SurfaceHit& hit) const { return brdf(hit).kd; }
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
