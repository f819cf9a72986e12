// Octave sums over PerlinNoise (formulas in fbm.h). Every sum runs the same recurrence,
// amplitude *= q and frequency *= 2 per octave, so fbm with n octaves is fbm with n − 1
// octaves plus exactly the n-th term, bit for bit in the frequency (doubling is exact).
#include "textures/fbm.h"

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace penumbra {

std::string validateFbm(const FbmParams& params) {
    std::ostringstream why;
    if (params.octaves < 1 || params.octaves > Fbm::kMaxOctaves) {
        why << "octaves must be an integer in 1.." << Fbm::kMaxOctaves << " (got " << params.octaves << ")";
    } else if (!(params.persistence >= 0.0f && params.persistence <= 1.0f)) {
        why << "persistence must be in [0, 1] (got " << params.persistence << ")";
    } else if (!(params.frequency > 0.0f && std::isfinite(params.frequency))) {
        why << "frequency must be a finite number > 0 (got " << params.frequency << ")";
    } else if (!std::isfinite(params.amplitude)) {
        why << "amplitude must be a finite number (got " << params.amplitude << ")";
    }
    return why.str();
}

Fbm::Fbm(const PerlinNoise& noise, const FbmParams& params) : noise_(noise), params_(params) {
    const std::string problem = validateFbm(params);
    if (!problem.empty()) throw Error("fbm: " + problem);
}

Fbm Fbm::shifted(const Vec3& offset) const {
    Fbm result = *this;
    result.offset_ = offset_ + offset;
    double frequency = params_.frequency;
    for (int i = 0; i < params_.octaves; ++i, frequency *= 2.0) {
        int cells[3];
        for (size_t a = 0; a < 3; ++a) {
            // float × float × 2ⁱ is exact in double (48 significant bits), and so are the
            // rounding split and the reduction modulo the period.
            const double s = frequency * double(result.offset_[a]);
            const double k = std::isfinite(s) ? std::nearbyint(s) : 0.0;
            result.remainder_[size_t(i)][a] = float(s - k);
            cells[a] = int(std::fmod(k, double(PerlinNoise::kPeriod)));
        }
        result.cellShift_[size_t(i)] = {cells[0], cells[1], cells[2]};
    }
    return result;
}

float Fbm::octaveSum(const Vec3& p, bool absolute) const {
    float sum = 0.0f, amplitude = params_.amplitude, frequency = params_.frequency;
    for (int i = 0; i < params_.octaves; ++i) {
        const float n = octaveNoise(i, p * frequency + remainder_[size_t(i)]);
        sum += amplitude * (absolute ? std::abs(n) : n);
        amplitude *= params_.persistence;
        frequency *= 2.0f;
    }
    return sum;
}

float Fbm::octaveSumAndGradient(const Vec3& p, bool absolute, Vec3& gradient) const {
    float sum = 0.0f, amplitude = params_.amplitude, frequency = params_.frequency;
    gradient = Vec3();
    for (int i = 0; i < params_.octaves; ++i) {
        Vec3 gi;
        const float n = octaveNoiseAndGradient(i, p * frequency + remainder_[size_t(i)], gi);
        sum += amplitude * (absolute ? std::abs(n) : n);
        // d/dp n(f·p) = f·∇n(f·p), and d|n| = sign(n)·dn
        const float sign = !absolute ? 1.0f : n > 0.0f ? 1.0f : (n < 0.0f ? -1.0f : 0.0f);
        gradient += gi * (sign * amplitude * frequency);
        amplitude *= params_.persistence;
        frequency *= 2.0f;
    }
    return sum;
}

float Fbm::value(const Vec3& p) const { return octaveSum(p, false); }
float Fbm::turbulence(const Vec3& p) const { return octaveSum(p, true); }
float Fbm::valueAndGradient(const Vec3& p, Vec3& gradient) const { return octaveSumAndGradient(p, false, gradient); }
float Fbm::turbulenceAndGradient(const Vec3& p, Vec3& gradient) const {
    return octaveSumAndGradient(p, true, gradient);
}

Vec3 Fbm::gradient(const Vec3& p) const {
    Vec3 g;
    valueAndGradient(p, g);
    return g;
}

Vec3 Fbm::turbulenceGradient(const Vec3& p) const {
    Vec3 g;
    turbulenceAndGradient(p, g);
    return g;
}

float Fbm::bound() const {
    float amplitudeSum = 0.0f, amplitude = std::abs(params_.amplitude);
    for (int i = 0; i < params_.octaves; ++i) {
        amplitudeSum += amplitude;
        amplitude *= params_.persistence;
    }
    return noise_.bound() * amplitudeSum;
}

}  // namespace penumbra
