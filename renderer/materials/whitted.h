// Whitted: the seed's classic coefficient material, L = kd·(diffuse direct) + ks·(Phong direct,
// exponent e; materials/brdf.h) + kr·L(mirror direction) + kt·L(refracted direction, index ior). The
// coefficients are constant weights, not Fresnel terms (use glass for physical dielectrics);
// Every coefficient may be textured. Inside/outside for the refraction comes from the hit
// record; under total internal reflection the kt part is lost (the seed's behaviour).
#pragma once

#include "materials/fresnel.h"
#include "materials/material.h"
#include "textures/texture.h"

namespace penumbra {

struct WhittedCoefficients {
    TexturedColor kd{Color(0.5f)};
    TexturedColor ks{Color(0.0f)}, kr{Color(0.0f)}, kt{Color(0.0f)};
    TexturedScalar exponent{8.0f};
    TexturedScalar ior{1.5f};
};

class WhittedMaterial final : public Material {
  public:
    explicit WhittedMaterial(WhittedCoefficients c) : c_(std::move(c)) {}

    Brdf brdf(const SurfaceHit& hit) const override { return {c_.kd.at(hit), c_.ks.at(hit), c_.exponent.at(hit)}; }

    int specular(const SurfaceHit& hit, const Vec3& wo, SpecularLobe lobes[2]) const override {
        int n = 0;
        if (!c_.kr.isBlack()) lobes[n++] = {reflect(wo, hit.ns), c_.kr.at(hit), false};
        Vec3 wt;
        const float ior = c_.ior.at(hit);
        if (!c_.kt.isBlack() && refract(wo, hit.ns, hit.frontFace ? ior : 1.0f / ior, wt))
            lobes[n++] = {wt, c_.kt.at(hit), true};
        return n;
    }

  private:
    WhittedCoefficients c_;
};

}  // namespace penumbra
