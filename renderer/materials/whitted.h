// Whitted: the seed's classic coefficient material, L = kd·(diffuse direct) + ks·(Blinn–Phong
// direct, exponent e) + kr·L(mirror direction) + kt·L(refracted direction, index ior). The
// coefficients are constant weights, not Fresnel terms (use glass for physical dielectrics);
// kd may be textured. Inside/outside for the refraction comes from the hit record.
#pragma once

#include "materials/fresnel.h"
#include "materials/matte.h"
#include "materials/phong.h"

namespace penumbra {

struct WhittedCoefficients {
    TexturedColor kd{Color(0.5f)};
    Color ks{0.0f}, kr{0.0f}, kt{0.0f};
    float exponent = 32;
    float ior = 1.5f;
};

class WhittedMaterial final : public Material {
  public:
    explicit WhittedMaterial(WhittedCoefficients c) : c_(std::move(c)) {}

    bool hasBrdf() const override { return !c_.kd.isBlack() || !c_.ks.isBlack(); }
    Color brdf(const SurfaceHit& hit, const Vec3& wo, const Vec3& wi) const override {
        return lambert(c_.kd.at(hit), hit, wo, wi) + blinnPhong(c_.ks, c_.exponent, hit, wo, wi);
    }
    Color albedo(const SurfaceHit& hit) const override { return c_.kd.at(hit); }

    int specular(const SurfaceHit& hit, const Vec3& wo, SpecularLobe lobes[2]) const override {
        int n = 0;
        if (!c_.kr.isBlack()) lobes[n++] = {reflect(wo, hit.ns), c_.kr, false};
        Vec3 wt;
        if (!c_.kt.isBlack() && refract(wo, hit.ns, hit.frontFace ? c_.ior : 1.0f / c_.ior, wt))
            lobes[n++] = {wt, c_.kt, true};
        return n;
    }

  private:
    WhittedCoefficients c_;
};

}  // namespace penumbra
