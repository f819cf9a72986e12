// NoisePattern: the fBm of noise.h/fbm.h as a pattern, value(p) = fbm(p), or with
// `turbulence` set, value(p) = turbulence(p) = Σ a·qⁱ·|n(f·2ⁱ·p)|.
// Range: fbm ∈ [−bound(), bound()] (signed, about [−a·Σqⁱ, a·Σqⁱ]; ≈ [−1.94, 1.94] with the
// defaults), turbulence ∈ [0, bound()]. A colour ramp over [0,1] clamps, so a caller that wants
// the whole signed range on a ramp maps it first (e.g. 0.5 + 0.5·value/bound()).
// gradient(p) is analytic (fbm.h), for bump mapping.
//
// Parameters (NoisePatternParams):
//   seed           uint64         0        selects the noise (permutation) — same seed, same field
//   interpolation  Interpolation  Quintic  Quintic = gradient noise, Cosine = the text's value noise
//   fbm            FbmParams      fbm.h    octaves 4, persistence 0.5, frequency 1, amplitude 1
//   turbulence     bool           false    sum |noise| instead of noise
#pragma once

#include <cstdint>
#include <string>

#include "math/vec3.h"
#include "textures/fbm.h"
#include "textures/noise.h"
#include "textures/pattern.h"

namespace penumbra {

struct NoisePatternParams {
    uint64_t seed = 0;
    Interpolation interpolation = Interpolation::Quintic;
    FbmParams fbm;
    bool turbulence = false;
};

// "" when valid, else what is wrong and what is allowed.
std::string validateNoisePattern(const NoisePatternParams& params);

class NoisePattern : public Pattern {
  public:
    // Throws Error with validateNoisePattern's message when the parameters are invalid.
    explicit NoisePattern(const NoisePatternParams& params);

    float value(const Vec3& p) const override;
    bool hasGradient() const override { return true; }
    Vec3 gradient(const Vec3& p) const override;
    float bound() const { return fbm_.bound(); }
    const NoisePatternParams& params() const { return params_; }

  private:
    NoisePatternParams params_;
    Fbm fbm_;
};

}  // namespace penumbra
