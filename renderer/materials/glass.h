// Glass: a smooth dielectric of index of refraction `ior` (outside is vacuum, index 1) with
// the exact Fresnel equations: reflection weight R, refraction weight 1 − R, total internal
// reflection from inside beyond the critical angle. Inside/outside comes from the hit record
// (frontFace: the ray arrived from outside). Optional Beer–Lambert absorption: a path of length
// d inside transmits absorption^(density·d) per channel (absorption = the colour transmitted
// through one unit at density 1). Nested or touching dielectrics are not handled: every glass
// surface is taken as an interface between this glass and vacuum. Shadow rays are blocked by
// glass, as in pbrt's Whitted integrator (no caustics).
#pragma once

#include <cmath>

#include "materials/fresnel.h"
#include "materials/material.h"
#include "textures/texture.h"

namespace penumbra {

class GlassMaterial final : public Material {
  public:
    GlassMaterial(TexturedScalar ior, const Color& absorption, float density) : ior_(std::move(ior)) {
        for (int k = 0; k < 3; ++k)
            sigma_[k] = absorption[k] > 0 ? -std::log(absorption[k]) * density : INFINITY;
        absorbs_ = density > 0 && !(absorption == Color(1.0f));
    }

    void bsdf(const SurfaceHit& hit, Bsdf& out) const override {
        const float ior = ior_.at(hit);
        const float eta = hit.frontFace ? ior : 1.0f / ior;  // n_transmitted / n_incident
        const float R = fresnelDielectric(dot(hit.wo, hit.ns), eta);
        out.addDelta({reflect(hit.wo, hit.ns), Color(R), false});
        Vec3 wt;
        if (R < 1 && refract(hit.wo, hit.ns, eta, wt)) out.addDelta({wt, Color(1 - R), true});
    }
    Color albedo(const SurfaceHit&) const override { return Color(1.0f); }

    Color interiorTransmittance(float distance) const override {
        if (!absorbs_) return Color(1.0f);
        return {std::exp(-sigma_[0] * distance), std::exp(-sigma_[1] * distance), std::exp(-sigma_[2] * distance)};
    }

  private:
    TexturedScalar ior_;
    float sigma_[3];
    bool absorbs_;
};

}  // namespace penumbra
