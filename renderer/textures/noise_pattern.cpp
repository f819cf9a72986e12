// NoisePattern: fBm or turbulence of seeded noise (see noise_pattern.h).
#include "textures/noise_pattern.h"

namespace penumbra {

std::string validateNoisePattern(const NoisePatternParams& params) { return validateFbm(params.fbm); }

NoisePattern::NoisePattern(const NoisePatternParams& params)
    : params_(params), fbm_(PerlinNoise(params.seed, params.interpolation), params.fbm) {}

float NoisePattern::value(const Vec3& p) const { return params_.turbulence ? fbm_.turbulence(p) : fbm_.value(p); }

Vec3 NoisePattern::gradient(const Vec3& p) const {
    return params_.turbulence ? fbm_.turbulenceGradient(p) : fbm_.gradient(p);
}

}  // namespace penumbra
