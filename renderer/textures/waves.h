// Periodic waves of period 1 that turn a smooth field into bands (marble, wood), as in the
// origin text's RTNoise.cpp:
//   fract(x)        = x − ⌊x⌋ ∈ [0,1)                     sawtooth, jumps by −1 at integers
//   cycloidal(x)    = sin(2π·fract(x)) ∈ [−1,1]           the text's cycloidal(); = sin 2πx
//   triangleWave(x) = 2·min(fract(x), 1 − fract(x)) ∈ [0,1]   0 at integers, 1 at half-integers
// with derivatives cycloidal′(x) = 2π·cos(2πx) and triangleWave′(x) = +2 on [k, k + ½),
// −2 on [k + ½, k + 1) (a one-sided choice at the kinks). For float and double; non-finite x
// gives NaN, as the maths.
#pragma once

#include <cmath>
#include <limits>

namespace penumbra {

template <typename T>
T fract(T x) {
    const T f = x - std::floor(x);
    // x slightly below an integer (−1e-9, say) rounds x − ⌊x⌋ up to 1; keep the range [0,1).
    return f >= T(1) ? T(1) - std::numeric_limits<T>::epsilon() / 2 : f;
}

template <typename T>
T cycloidal(T x) {
    // Reducing to one period first keeps sin's argument small, so large x loses no accuracy
    // inside sin (the text's fmod serves the same purpose).
    constexpr T kTwoPi = T(6.28318530717958647692);
    return std::sin(kTwoPi * fract(x));
}

template <typename T>
T cycloidalSlope(T x) {
    constexpr T kTwoPi = T(6.28318530717958647692);
    return kTwoPi * std::cos(kTwoPi * fract(x));
}

template <typename T>
T triangleWave(T x) {
    const T f = fract(x);
    return T(2) * (f > T(0.5) ? T(1) - f : f);
}

template <typename T>
T triangleWaveSlope(T x) {
    return fract(x) < T(0.5) ? T(2) : T(-2);
}

}  // namespace penumbra
