// Brdf: the non-delta part of every material, resolved for one hit (textures evaluated once,
// not once per light sample): a Lambertian lobe kd/π plus an energy-normalised Blinn–Phong
// lobe ks·(e + 8)/(8π)·cos^e θh, θh the angle between the shading normal and the half vector of
// wo and wi. The (e + 8)/(8π) factor keeps the lobe's directional albedo at most ks for every
// exponent e (Akenine-Möller et al., "Real-Time Rendering", §9.8): a shinier surface gets a
// smaller, brighter highlight, not more energy. Both lobes reflect only: wo and wi must lie on
// the side of the shading normal ns (which faces wo). Values in sr⁻¹.
#pragma once

#include <cmath>

#include "math/color.h"
#include "math/vec3.h"

namespace penumbra {

struct Brdf {
    Color kd;
    Color ks;
    float exponent = 0;

    bool isBlack() const { return kd.isBlack() && ks.isBlack(); }

    static bool reflects(const Vec3& ns, const Vec3& wo, const Vec3& wi) { return dot(ns, wi) > 0 && dot(ns, wo) > 0; }

    Color diffuse(const Vec3& ns, const Vec3& wo, const Vec3& wi) const {
        return reflects(ns, wo, wi) ? kd * float(1.0 / M_PI) : Color();
    }
    Color glossy(const Vec3& ns, const Vec3& wo, const Vec3& wi) const {
        if (ks.isBlack() || !reflects(ns, wo, wi)) return {};
        const float cosH = std::max(0.0f, dot(ns, normalize(wo + wi)));
        return ks * float((exponent + 8) / (8 * M_PI) * std::pow(cosH, exponent));
    }
    Color eval(const Vec3& ns, const Vec3& wo, const Vec3& wi) const { return diffuse(ns, wo, wi) + glossy(ns, wo, wi); }
};

}  // namespace penumbra
