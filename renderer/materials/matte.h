// Matte: a Lambertian reflector of albedo ρ (linear RGB in [0,1], constant or textured); BRDF
// ρ/π on the side of the shading normal that wo lies on, zero for wi on the other side.
#pragma once

#include <cmath>

#include "materials/material.h"
#include "textures/texture.h"

namespace penumbra {

// Lambert's lobe, shared by every material with a diffuse part.
inline Color lambert(const Color& albedo, const SurfaceHit& hit, const Vec3& wo, const Vec3& wi) {
    // Reflection only: light from behind the (side-corrected) shading normal does not pass.
    return dot(hit.ns, wi) > 0 && dot(hit.ns, wo) > 0 ? albedo * float(1.0 / M_PI) : Color();
}

class MatteMaterial final : public Material {
  public:
    explicit MatteMaterial(TexturedColor albedo) : albedo_(std::move(albedo)) {}

    Color brdf(const SurfaceHit& hit, const Vec3& wo, const Vec3& wi) const override {
        return lambert(albedo_.at(hit), hit, wo, wi);
    }
    Color albedo(const SurfaceHit& hit) const override { return albedo_.at(hit); }

  private:
    TexturedColor albedo_;
};

}  // namespace penumbra
