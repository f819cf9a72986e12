// Whitted: the seed's classic coefficient material, L = kd·(diffuse direct) + ks·(Phong direct,
// exponent e; materials/phong_lobe.h) + kr·L(mirror direction) + kt·L(refracted direction, index ior). The
// coefficients are constant weights, not Fresnel terms (use glass for physical dielectrics);
// Every coefficient may be textured. Inside/outside for the refraction comes from the hit
// record; under total internal reflection the kt part is lost (the seed's behaviour).
#pragma once

#include "materials/fresnel.h"
#include "materials/diffuse_and_phong.h"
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

    void bsdf(const SurfaceHit& hit, Bsdf& out) const override {
        addDiffuseAndPhong(hit, c_.kd.at(hit), c_.ks.at(hit), c_.exponent.at(hit), out);
        if (!c_.kr.isBlack()) out.addDelta({reflect(hit.wo, hit.ns), c_.kr.at(hit), false});
        Vec3 wt;
        const float ior = c_.ior.at(hit);
        if (!c_.kt.isBlack() && refract(hit.wo, hit.ns, hit.frontFace ? ior : 1.0f / ior, wt))
            out.addDelta({wt, c_.kt.at(hit), true});
    }
    Color albedo(const SurfaceHit& hit) const override { return c_.kd.at(hit); }

  private:
    WhittedCoefficients c_;
};

}  // namespace penumbra
