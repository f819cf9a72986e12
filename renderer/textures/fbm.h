// Fbm: fractional Brownian motion and turbulence, the octave sums of the origin text's
// "PerlinNoise": you choose an amplitude a and a frequency f for the first function; each
// further octave doubles the frequency and multiplies the amplitude by the persistence q.
//
//   fbm(p)        = Σ_{i=0}^{octaves−1} a·qⁱ · n(f·2ⁱ·p)
//   turbulence(p) = Σ_{i=0}^{octaves−1} a·qⁱ · |n(f·2ⁱ·p)|
//   ∇fbm(p)        = Σ a·qⁱ · f·2ⁱ · ∇n(f·2ⁱ·p)                  (chain rule for the frequency)
//   ∇turbulence(p) = Σ a·qⁱ · f·2ⁱ · sign(n(f·2ⁱ·p)) · ∇n(f·2ⁱ·p)   (sign(0) = 0; |n| has a kink
//                    where n = 0, so this is a one-sided choice there)
//
// n is PerlinNoise (noise.h). |fbm| ≤ bound() = n.bound()·|a|·Σ qⁱ and turbulence ∈ [0, bound()].
// The text's pseudocode starts at `Amplitude = material.a * Persistence`, contradicting its own
// prose ("an amplitude for the first function"); we follow the prose, so one octave is exactly
// a·n(f·p) and a alone sets the overall scale.
//
// shifted(o) is the same sum at p + o, for patterns that need a second, independent noise value
// at an offset point (marble). Octave i evaluates n(f·2ⁱ·p + rᵢ, kᵢ) with the integer lattice
// shift kᵢ = round(f·2ⁱ·o) and the remainder rᵢ = f·2ⁱ·o − kᵢ ∈ [−½, ½] (noise.h's exact
// cell shift), so a large o costs no precision — evaluated naively at p + o = (1000, …), float
// would keep only ~6e-5 of p, and bump mapping by finite differences would see the steps.
//
// Parameters (FbmParams):
//   octaves     int    4    1..16 (the text recommends 2..8; octave 16 is 2^15 times finer)
//   persistence float  0.5  0..1; amplitude ratio between successive octaves, larger = rougher
//   frequency   float  1    > 0, lattice cells per texture-space unit of the first octave
//   amplitude   float  1    finite; the first octave's amplitude (negative flips the sign)
#pragma once

#include <array>
#include <string>

#include "math/vec3.h"
#include "textures/noise.h"

namespace penumbra {

struct FbmParams {
    int octaves = 4;
    float persistence = 0.5f;
    float frequency = 1.0f;
    float amplitude = 1.0f;
};

// "" when the parameters are valid, else what is wrong and what is allowed.
std::string validateFbm(const FbmParams& params);

class Fbm {
  public:
    static constexpr int kMaxOctaves = 16;

    // Throws Error (core/error.h) with validateFbm's message when the parameters are invalid.
    Fbm(const PerlinNoise& noise, const FbmParams& params);

    float value(const Vec3& p) const;
    Vec3 gradient(const Vec3& p) const;
    float turbulence(const Vec3& p) const;
    Vec3 turbulenceGradient(const Vec3& p) const;
    // Value and gradient in one pass over the octaves.
    float valueAndGradient(const Vec3& p, Vec3& gradient) const;
    float turbulenceAndGradient(const Vec3& p, Vec3& gradient) const;

    // This fbm with its domain moved by `offset`: shifted(o).value(p) = value(p + o), without
    // the precision loss of adding a large o to p (see the top of this file). Offsets add up.
    Fbm shifted(const Vec3& offset) const;

    // The bound on |value(p)| and on turbulence(p): n.bound()·|a|·Σ qⁱ.
    float bound() const;
    const FbmParams& params() const { return params_; }
    const PerlinNoise& noise() const { return noise_; }
    const Vec3& offset() const { return offset_; }

  private:
    // The octave sum of n (fbm) or of |n| (turbulence, `absolute`), alone or with its gradient:
    // the one loop behind the four public sums.
    float octaveSum(const Vec3& p, bool absolute) const;
    float octaveSumAndGradient(const Vec3& p, bool absolute, Vec3& gradient) const;
    // The point of octave i (f·2ⁱ·p + rᵢ) and its noise value / gradient there.
    float octaveNoise(int i, const Vec3& pOctave) const { return noise_.noise(pOctave, cellShift_[size_t(i)]); }
    float octaveNoiseAndGradient(int i, const Vec3& pOctave, Vec3& gradient) const {
        return noise_.noiseAndGradient(pOctave, cellShift_[size_t(i)], gradient);
    }

    PerlinNoise noise_;
    FbmParams params_;
    Vec3 offset_;
    // Per octave: the remainder rᵢ and the lattice shift kᵢ of f·2ⁱ·offset (all 0 unshifted).
    std::array<Vec3, kMaxOctaves> remainder_{};
    std::array<LatticeShift, kMaxOctaves> cellShift_{};
};

}  // namespace penumbra
