// WoodPattern: growth rings about the texture-space z axis (the trunk; orient it with the
// texture transform), each ring shifted by noise:
//   ρ = √(x² + y²),   value(p) = fract(F·ρ + T·fbm(p)) ∈ [0,1)
// a sawtooth across each ring: 0 at the ring's inner edge rising to 1 at the next ring, where it
// drops back to 0 — the sharp late-wood/early-wood boundary; a colour ramp gives it its colours.
// With T = 0 the noise drops out: value(p) = fract(F·ρ), rings at ρ = k/F.
// The origin text only says "a variant for wood-like patterns is in the source (RTNoise.cpp)";
// that source is not part of the text, so this is a reconstruction: the classic wood of the
// period, in the text's style (noise added to the argument of a periodic function).
// gradient(p) = F·(x, y, 0)/ρ + T·∇fbm(p): exact away from the ring boundaries (where the value
// jumps by −1) and the axis (where the radial term is undefined and taken as 0).
//
// Parameters (WoodParams):
//   seed           uint64         0        selects the noise
//   interpolation  Interpolation  Quintic  Quintic = gradient noise, Cosine = the text's value noise
//   fbm            FbmParams      fbm.h    octaves 4, persistence 0.5, frequency 1, amplitude 1
//   ringFrequency  float          4        F > 0, rings per texture-space unit of radius
//   turbulence     float          0.25     T ≥ 0, noise shift of the rings in ring widths per unit
//                                          of fbm (0.25 · |fbm| ≲ 0.5 rings with the defaults)
#pragma once

#include <cstdint>
#include <string>

#include "math/vec3.h"
#include "textures/fbm.h"
#include "textures/noise.h"
#include "textures/pattern.h"

namespace penumbra {

struct WoodParams {
    uint64_t seed = 0;
    Interpolation interpolation = Interpolation::Quintic;
    FbmParams fbm;
    float ringFrequency = 4.0f;
    float turbulence = 0.25f;
};

// "" when valid, else what is wrong and what is allowed.
std::string validateWood(const WoodParams& params);

class WoodPattern : public Pattern {
  public:
    // Throws Error with validateWood's message when the parameters are invalid.
    explicit WoodPattern(const WoodParams& params);

    float value(const Vec3& p) const override;
    bool hasGradient() const override { return true; }
    Vec3 gradient(const Vec3& p) const override;
    const WoodParams& params() const { return params_; }

  private:
    WoodParams params_;
    Fbm fbm_;
};

}  // namespace penumbra
