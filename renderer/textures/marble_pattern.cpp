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
    : params_(checked(params)), fbm_(PerlinNoise(params.seed, params.interpolation), params.fbm) {}

float MarblePattern::value(const Vec3& p) const {
    const float turbulence = params_.turbulence;
    Vec3 pBent = p;
    // T = 0 must give the exact shells, so skip the noise rather than multiply it by zero.
    if (turbulence != 0.0f) {
        const float r = fbm_.value(p), r2 = fbm_.value(p + params_.offset);
        pBent.x += turbulence * cycloidal(p.x + r);
        pBent.y += turbulence * cycloidal(p.y + r2);
    }
    return triangleWave(length(pBent));
}

Vec3 MarblePattern::gradient(const Vec3& p) const {
    const float turbulence = params_.turbulence;
    Vec3 pBent = p;
    Vec3 dxBent(1, 0, 0), dyBent(0, 1, 0);  // ∇x′, ∇y′
    if (turbulence != 0.0f) {
        Vec3 dr, dr2;
        const float r = fbm_.valueAndGradient(p, dr), r2 = fbm_.valueAndGradient(p + params_.offset, dr2);
        pBent.x += turbulence * cycloidal(p.x + r);
        pBent.y += turbulence * cycloidal(p.y + r2);
        dxBent += (Vec3(1, 0, 0) + dr) * (turbulence * cycloidalSlope(p.x + r));
        dyBent += (Vec3(0, 1, 0) + dr2) * (turbulence * cycloidalSlope(p.y + r2));
    }
    const float radius = length(pBent);
    if (!(radius > 0.0f)) return Vec3();
    const Vec3 dRadius = (dxBent * pBent.x + dyBent * pBent.y + Vec3(0, 0, pBent.z)) / radius;
    return dRadius * triangleWaveSlope(radius);
}

}  // namespace penumbra
