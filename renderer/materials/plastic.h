// Plastic: a matte base of albedo kd plus an energy-normalised Blinn–Phong highlight of
// reflectance ks and exponent e (materials/phong.h), both lit by point and quad lights.
// kd + ks should stay ≤ 1 per channel for energy conservation (the parser checks).
#pragma once

#include "materials/matte.h"
#include "materials/phong.h"

namespace penumbra {

class PlasticMaterial final : public Material {
  public:
    PlasticMaterial(TexturedColor kd, const Color& ks, float exponent) : kd_(std::move(kd)), ks_(ks), exponent_(exponent) {}

    Color brdf(const SurfaceHit& hit, const Vec3& wo, const Vec3& wi) const override {
        return lambert(kd_.at(hit), hit, wo, wi) + blinnPhong(ks_, exponent_, hit, wo, wi);
    }
    Color albedo(const SurfaceHit& hit) const override { return kd_.at(hit); }

  private:
    TexturedColor kd_;
    Color ks_;
    float exponent_;
};

}  // namespace penumbra
