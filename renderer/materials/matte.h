// Matte: a Lambertian reflector of albedo ρ (linear RGB in [0,1]); BRDF ρ/π on the side of the
// shading normal that wo lies on, zero for wi on the other side.
#pragma once

#include <cmath>

#include "materials/material.h"

namespace penumbra {

class MatteMaterial final : public Material {
  public:
    explicit MatteMaterial(const Color& albedo) : albedo_(albedo), brdf_(albedo * float(1.0 / M_PI)) {}

    Color brdf(const SurfaceHit& hit, const Vec3& wo, const Vec3& wi) const override {
        // Reflection only: light from behind the (side-corrected) shading normal does not pass.
        return dot(hit.ns, wi) > 0 && dot(hit.ns, wo) > 0 ? brdf_ : Color();
    }
    Color albedo(const SurfaceHit&) const override { return albedo_; }

  private:
    Color albedo_;
    Color brdf_;
};

}  // namespace penumbra
