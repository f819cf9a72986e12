// Brdf: the non-delta part of every material, resolved for one hit (textures evaluated once,
// not once per light sample): a Lambertian lobe kd/π plus an energy-normalised Phong lobe
// ks·(e + 2)/(2π)·max(0, r·wi)^e around the mirror direction r of wo (Lafortune and Willems'
// "modified Phong"). The (e + 2)/(2π) factor makes the lobe's directional albedo exactly ks at
// normal incidence and less elsewhere, for every exponent e: a shinier surface gets a smaller,
// brighter highlight, not more energy. Phong's lobe rather than Blinn's half-vector one for two
// reasons: it is the seed's highlight (the light mirrored about the normal, sharpened by how
// closely it meets the viewer), and a cosine power about a fixed axis integrates in closed
// form over a polygonal light (lights/polygon_moments.h), which the ratio estimator needs.
// Both lobes reflect only: wo and wi must lie on the side of the shading normal ns (which
// faces wo). Values in sr⁻¹.
#pragma once

#include <cmath>

#include "materials/fresnel.h"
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
        const float cosAlpha = dot(reflect(wo, ns), wi);
        if (!(cosAlpha > 0)) return {};
        return ks * (glossyNormalization() * std::pow(cosAlpha, exponent));
    }
    float glossyNormalization() const { return float((exponent + 2) / (2 * M_PI)); }
    // The exponent where the glossy lobe has a closed-form integral over a polygon (an integer
    // up to kMaxClosedFormExponent: the recurrence costs O(e)), else -1.
    static constexpr int kMaxClosedFormExponent = 1024;
    int closedFormExponent() const {
        return exponent == std::floor(exponent) && exponent <= kMaxClosedFormExponent ? int(exponent) : -1;
    }
    Color eval(const Vec3& ns, const Vec3& wo, const Vec3& wi) const { return diffuse(ns, wo, wi) + glossy(ns, wo, wi); }
};

}  // namespace penumbra
