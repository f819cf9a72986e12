// Mirror: perfect specular reflection with reflectance `color` per channel, no Fresnel
// (a metal-like mirror that reflects the same at every angle). No diffuse part: it takes no
// shadow rays; it shows lights through its reflection rays.
#pragma once

#include "materials/fresnel.h"
#include "materials/material.h"

namespace penumbra {

class MirrorMaterial final : public Material {
  public:
    explicit MirrorMaterial(const Color& reflectance) : reflectance_(reflectance) {}

    bool hasBrdf() const override { return false; }
    Color brdf(const SurfaceHit&, const Vec3&, const Vec3&) const override { return {}; }
    Color albedo(const SurfaceHit&) const override { return reflectance_; }
    int specular(const SurfaceHit& hit, const Vec3& wo, SpecularLobe lobes[2]) const override {
        lobes[0] = {reflect(wo, hit.ns), reflectance_, false};
        return 1;
    }

  private:
    Color reflectance_;
};

}  // namespace penumbra
