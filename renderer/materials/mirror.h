// Mirror: perfect specular reflection with reflectance `color` per channel (may be textured), no Fresnel
// (a metal-like mirror that reflects the same at every angle). No diffuse part: it takes no
// shadow rays; it shows lights through its reflection rays.
#pragma once

#include "materials/fresnel.h"
#include "materials/material.h"
#include "textures/texture.h"

namespace penumbra {

class MirrorMaterial final : public Material {
  public:
    explicit MirrorMaterial(TexturedColor reflectance) : reflectance_(std::move(reflectance)) {}

    Brdf brdf(const SurfaceHit&) const override { return {}; }
    Color albedo(const SurfaceHit& hit) const override { return reflectance_.at(hit); }
    int specular(const SurfaceHit& hit, const Vec3& wo, SpecularLobe lobes[2]) const override {
        lobes[0] = {reflect(wo, hit.ns), reflectance_.at(hit), false};
        return 1;
    }

  private:
    TexturedColor reflectance_;
};

}  // namespace penumbra
