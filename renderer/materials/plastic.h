// Plastic: a matte base of albedo kd plus an energy-normalised Phong highlight of reflectance
// ks and exponent e (materials/phong_lobe.h), both lit by point and quad lights.
// kd + ks should stay ≤ 1 per channel for energy conservation (the parser checks).
#pragma once

#include "materials/diffuse_and_phong.h"
#include "materials/material.h"
#include "textures/texture.h"

namespace penumbra {

class PlasticMaterial final : public Material {
  public:
    PlasticMaterial(TexturedColor kd, TexturedColor ks, TexturedScalar exponent)
        : kd_(std::move(kd)), ks_(std::move(ks)), exponent_(std::move(exponent)) {}

    void bsdf(const SurfaceHit& hit, Bsdf& out) const override {
        addDiffuseAndPhong(hit, kd_.at(hit), ks_.at(hit), exponent_.at(hit), out);
    }
    Color albedo(const SurfaceHit& hit) const override { return kd_.at(hit); }

  private:
    TexturedColor kd_, ks_;
    TexturedScalar exponent_;
};

}  // namespace penumbra
