// WoodPattern: noise-shifted growth rings (formula and gradient in wood_pattern.h).
#include "textures/wood_pattern.h"

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "textures/waves.h"

namespace penumbra {

std::string validateWood(const WoodParams& params) {
    std::string why = validateFbm(params.fbm);
    if (!why.empty()) return why;
    std::ostringstream out;
    if (!(params.ringFrequency > 0.0f && std::isfinite(params.ringFrequency))) {
        out << "ringFrequency must be a finite number > 0 (got " << params.ringFrequency << ")";
    } else if (!(params.turbulence >= 0.0f && std::isfinite(params.turbulence))) {
        out << "turbulence must be a finite number >= 0 (got " << params.turbulence << ")";
    }
    return out.str();
}

namespace {
const WoodParams& checked(const WoodParams& params) {
    const std::string why = validateWood(params);
    if (!why.empty()) throw Error("wood: " + why);
    return params;
}
}  // namespace

WoodPattern::WoodPattern(const WoodParams& params)
    : params_(checked(params)), fbm_(PerlinNoise(params.seed, params.interpolation), params.fbm) {}

float WoodPattern::value(const Vec3& p) const {
    // The phase in double: F·ρ reaches tens of rings, where float would round the value to
    // ~1e-6 and spoil finite differences (bump mapping) at small steps.
    const double rho = std::hypot(double(p.x), double(p.y));
    // T = 0 must give the exact rings, so skip the noise rather than multiply it by zero.
    const double shift = params_.turbulence != 0.0f ? double(params_.turbulence) * fbm_.value(p) : 0.0;
    return float(fract(double(params_.ringFrequency) * rho + shift));
}

Vec3 WoodPattern::gradient(const Vec3& p) const {
    const float rho = std::hypot(p.x, p.y);
    Vec3 g = rho > 0.0f ? Vec3(p.x, p.y, 0.0f) * (params_.ringFrequency / rho) : Vec3();
    if (params_.turbulence != 0.0f) g += fbm_.gradient(p) * params_.turbulence;
    return g;
}

}  // namespace penumbra
