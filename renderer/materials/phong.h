// The energy-normalised Blinn–Phong lobe: f = ks·(e + 8)/(8π)·cos^e θh, θh the angle between
// the shading normal and the half vector of wo and wi. The (e + 8)/(8π) factor keeps the
// directional albedo of the lobe at most ks for any exponent e (Akenine-Möller et al.,
// "Real-Time Rendering", §9.8), so a shinier surface gets a brighter, smaller highlight, not
// more energy.
#pragma once

#include <cmath>

#include "geometry/surface_hit.h"
#include "math/color.h"

namespace penumbra {

inline Color blinnPhong(const Color& ks, float exponent, const SurfaceHit& hit, const Vec3& wo, const Vec3& wi) {
    if (!(dot(hit.ns, wi) > 0 && dot(hit.ns, wo) > 0)) return {};
    const Vec3 h = normalize(wo + wi);
    const float cosH = std::max(0.0f, dot(hit.ns, h));
    return ks * float((exponent + 8) / (8 * M_PI) * std::pow(cosH, exponent));
}

}  // namespace penumbra
