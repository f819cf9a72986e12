// Material: how a surface scatters light, as a factory of one Bsdf per hit (materials/bsdf.h):
// bsdf(hit, out) evaluates the material's textures at the hit and adds its lobes — non-delta
// lobes (Lambert, Phong, …) that direct lighting samples lights for, and delta lobes (mirror
// reflection, refraction) that the Whitted integrator follows. hit.ns faces hit.wo, and every
// direction points away from the surface.
// New materials derive from this class in materials/<name>.h and get a parser entry in
// scene/registry.cpp; new lobes derive from Lobe in materials/<name>_lobe.h.
#pragma once

#include <memory>

#include "geometry/surface_hit.h"
#include "materials/bsdf.h"
#include "math/color.h"
#include "textures/bump.h"

namespace penumbra {

class Material {
  public:
    virtual ~Material() = default;

    virtual void bsdf(const SurfaceHit& hit, Bsdf& out) const = 0;
    // The AOV's "albedo": the diffuse colour, or the specular tint of a purely specular material.
    virtual Color albedo(const SurfaceHit& hit) const = 0;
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
