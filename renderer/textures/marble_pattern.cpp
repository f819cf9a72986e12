// MarblePattern: noise-bent shells (formula and gradient in marble_pattern.h).
#include "textures/marble_pattern.h"

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "textures/waves.h"

namespace penumbra {

std::string validateMarble(const MarbleParams& params) {
    std::string why = validateFbm(params.fbm);
    if (!why.empty()) return why;
    std::ostringstream out;
    if (!(params.turbulence >= 0.0f && std::isfinite(params.turbulence))) {
        out << "turbulence must be a finite number >= 0 (got " << params.turbulence << ")";
    } else if (!isFinite(params.offset)) {
        out << "offset must be a finite vector";
    }
    return out.str();
}

namespace {
const MarbleParams& checked(const MarbleParams& params) {
    const std::string why = validateMarble(params);
    if (!why.empty()) throw Error("marble: " + why);
    return params;
}
}  // namespace

MarblePattern::MarblePattern(const MarbleParams& params)
    : params_(checked(params)),
      fbm_(PerlinNoise(params.seed, params.interpolation), params.fbm),
      fbmAtOffset_(fbm_.shifted(params.offset)) {}

// Both run in double after the fbm values: x + T·sin(…) and |p′| cancel and round, and the
// triangle wave's slope of 2 doubles that; in float the value would carry ~1e-6 of noise,
// enough to spoil finite differences (bump mapping) at small steps.

float MarblePattern::value(const Vec3& p) const {
    const double turbulence = params_.turbulence;
    Vec3d pBent(p);
    // T = 0 must give the exact shells, so skip the noise rather than multiply it by zero.
    if (turbulence != 0.0) {
        const double r = fbm_.value(p), r2 = fbmAtOffset_.value(p);
        pBent.x += turbulence * cycloidal(double(p.x) + r);
        pBent.y += turbulence * cycloidal(double(p.y) + r2);
    }
    return float(triangleWave(length(pBent)));
}

Vec3 MarblePattern::gradient(const Vec3& p) const {
    const double turbulence = params_.turbulence;
    Vec3d pBent(p);
    Vec3d dxBent(1, 0, 0), dyBent(0, 1, 0);  // ∇x′, ∇y′
    if (turbulence != 0.0) {
        Vec3 dr, dr2;
        const double r = fbm_.valueAndGradient(p, dr), r2 = fbmAtOffset_.valueAndGradient(p, dr2);
        const double phaseX = double(p.x) + r, phaseY = double(p.y) + r2;
        pBent.x += turbulence * cycloidal(phaseX);
        pBent.y += turbulence * cycloidal(phaseY);
        dxBent += (Vec3d(1, 0, 0) + Vec3d(dr)) * (turbulence * cycloidalSlope(phaseX));
        dyBent += (Vec3d(0, 1, 0) + Vec3d(dr2)) * (turbulence * cycloidalSlope(phaseY));
    }
    const double radius = length(pBent);
    if (!(radius > 0.0)) return Vec3();
    const Vec3d dRadius = (dxBent * pBent.x + dyBent * pBent.y + Vec3d(0, 0, pBent.z)) / radius;
    return Vec3(dRadius * triangleWaveSlope(radius));
}

}  // namespace penumbra
