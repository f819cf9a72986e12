// Periodic waves of period 1 that turn a smooth field into bands (marble, wood), as in the
// origin text's RTNoise.cpp:
//   fract(x)        = x − ⌊x⌋ ∈ [0,1)                     sawtooth, jumps by −1 at integers
//   cycloidal(x)    = sin(2π·fract(x)) ∈ [−1,1]           the text's cycloidal(); = sin 2πx
//   triangleWave(x) = 2·min(fract(x), 1 − fract(x)) ∈ [0,1]   0 at integers, 1 at half-integers
// with derivatives cycloidal′(x) = 2π·cos(2πx) and triangleWave′(x) = +2 on [k, k + ½),
// −2 on [k + ½, k + 1) (a one-sided choice at the kinks). Non-finite x gives NaN, as the maths.
#pragma once

#include <cmath>

namespace penumbra {

inline float fract(float x) {
    const float f = x - std::floor(x);
    // x slightly below an integer (−1e-9, say) rounds x − ⌊x⌋ up to 1.0f; keep the range [0,1).
    return f >= 1.0f ? 0x1.fffffep-1f : f;
}

inline float cycloidal(float x) {
    // Reducing to one period first keeps sin's argument small, so large x loses no accuracy
    // inside sin (the text's fmod serves the same purpose).
    constexpr float kTwoPi = 6.28318530717958647692f;
    return std::sin(kTwoPi * fract(x));
}

inline float cycloidalSlope(float x) {
    constexpr float kTwoPi = 6.28318530717958647692f;
    return kTwoPi * std::cos(kTwoPi * fract(x));
}

inline float triangleWave(float x) {
    const float f = fract(x);
    return 2.0f * (f > 0.5f ? 1.0f - f : f);
}

inline float triangleWaveSlope(float x) { return fract(x) < 0.5f ? 2.0f : -2.0f; }

}  // namespace penumbra
