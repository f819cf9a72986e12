// The diffuse-plus-highlight pair that plastic and whitted share: a Lambert lobe of albedo kd and
// a Phong lobe of reflectance ks and the exponent, each left out where it is black (it would
// add nothing but work).
#pragma once

#include "geometry/surface_hit.h"
#include "materials/bsdf.h"
#include "materials/lambert_lobe.h"
#include "materials/phong_lobe.h"

namespace penumbra {

inline void addDiffuseAndPhong(const SurfaceHit& hit, const Color& kd, const Color& ks, float exponent, Bsdf& out) {
    if (!kd.isBlack()) out.add<LambertLobe>(kd, hit.ns);
    if (!ks.isBlack()) out.add<PhongLobe>(ks, exponent, hit.ns, hit.wo);
}

}  // namespace penumbra
