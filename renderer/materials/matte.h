// Matte: a Lambertian reflector of albedo ρ (linear RGB in [0,1], constant or textured); BRDF
// ρ/π on the side of the shading normal that wo lies on.
#pragma once

#include "materials/lambert_lobe.h"
#include "materials/material.h"
#include "textures/texture.h"

namespace penumbra {

class MatteMaterial final : public Material {
  public:
    explicit MatteMaterial(TexturedColor albedo) : albedo_(std::move(albedo)) {}

    void bsdf(const SurfaceHit& hit, Bsdf& out) const override {
        const Color kd = albedo_.at(hit);
        if (!kd.isBlack()) out.add<LambertLobe>(kd, hit.ns);
    }
    Color albedo(const SurfaceHit& hit) const override { return albedo_.at(hit); }

  private:
    TexturedColor albedo_;
};

}  // namespace penumbra
