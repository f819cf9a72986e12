// Specular reflection and refraction: pure maths on unit vectors, all pointing away from the
// surface (wo toward the viewer, wi toward where light comes from), n the unit normal on the
// side of wo. eta is the relative index of refraction n_transmitted / n_incident.
#pragma once

#include <algorithm>
#include <cmath>

#include "math/vec3.h"

namespace penumbra {

inline Vec3 reflect(const Vec3& wo, const Vec3& n) { return n * (2 * dot(wo, n)) - wo; }

// Unpolarised dielectric Fresnel reflectance for light arriving at cos θi = cosThetaI > 0 from
// the medium of index n_i into n_t = eta·n_i: the average of the s and p reflectances of the
// exact Fresnel equations. 1 under total internal reflection.
inline float fresnelDielectric(float cosThetaI, float eta) {
    cosThetaI = std::clamp(cosThetaI, 0.0f, 1.0f);
    const float sin2ThetaT = (1 - cosThetaI * cosThetaI) / (eta * eta);
    if (sin2ThetaT >= 1) return 1;
    const float cosThetaT = std::sqrt(1 - sin2ThetaT);
    const float rs = (cosThetaI - eta * cosThetaT) / (cosThetaI + eta * cosThetaT);
    const float rp = (eta * cosThetaI - cosThetaT) / (eta * cosThetaI + cosThetaT);
    return 0.5f * (rs * rs + rp * rp);
}

// Snell's law: the direction wt into the other medium for wo on n's side; false under total
// internal reflection.
inline bool refract(const Vec3& wo, const Vec3& n, float eta, Vec3& wt) {
    const float cosThetaI = dot(wo, n);
    const float sin2ThetaT = std::max(0.0f, 1 - cosThetaI * cosThetaI) / (eta * eta);
    if (sin2ThetaT >= 1) return false;
    const float cosThetaT = std::sqrt(1 - sin2ThetaT);
    wt = -wo / eta + n * (cosThetaI / eta - cosThetaT);
    return true;
}

}  // namespace penumbra
