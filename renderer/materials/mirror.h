// Mirror: perfect specular reflection with reflectance `color` per channel (may be textured), no
// Fresnel (a metal-like mirror that reflects the same at every angle). No non-delta lobe: it
// takes no shadow rays; it shows lights through its reflection rays.
#pragma once

#include "materials/fresnel.h"
#include "materials/material.h"
#include "textures/texture.h"

namespace penumbra {

class MirrorMaterial final : public Material {
  public:
    explicit MirrorMaterial(TexturedColor reflectance) : reflectance_(std::move(reflectance)) {}

    void bsdf(const SurfaceHit& hit, Bsdf& out) const override {
        out.addDelta({reflect(hit.wo, hit.ns), reflectance_.at(hit), false});
    }
    Color albedo(const SurfaceHit& hit) const override { return reflectance_.at(hit); }

  private:
    TexturedColor reflectance_;
};

}  // namespace penumbra
