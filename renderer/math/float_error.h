// Floating-point error bookkeeping for robust secondary rays (pbrt-v4 §6.8).
// gamma(n) bounds the relative error of n chained float operations: n·ε / (1 − n·ε),
// ε = 2⁻²⁴ (half an ulp of 1). offsetRayOrigin moves a surface point off the surface
// along its geometric normal by at least its error bound, then rounds away from the
// surface so the spawned ray cannot re-hit the surface it leaves.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "math/vec3.h"

namespace penumbra {

constexpr float kMachineEpsilon = std::numeric_limits<float>::epsilon() * 0.5f;

constexpr float gamma(int n) { return (n * kMachineEpsilon) / (1 - n * kMachineEpsilon); }

inline uint32_t floatToBits(float f) {
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}
inline float bitsToFloat(uint32_t u) {
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
}

// The next float toward +∞ / −∞; ±0 handled so that nextUp(-0) > 0.
inline float nextFloatUp(float v) {
    if (std::isinf(v) && v > 0) return v;
    if (v == -0.0f) v = 0.0f;
    uint32_t ui = floatToBits(v);
    ui = v >= 0 ? ui + 1 : ui - 1;
    return bitsToFloat(ui);
}
inline float nextFloatDown(float v) {
    if (std::isinf(v) && v < 0) return v;
    if (v == 0.0f) v = -0.0f;
    uint32_t ui = floatToBits(v);
    ui = v > 0 ? ui - 1 : ui + 1;
    return bitsToFloat(ui);
}

// po moved one float further per axis in the direction of offset's component there (not where
// it is 0): the rounding of p + offset toward the side the offset points to.
inline Vec3 roundAway(Vec3 po, const Vec3& offset) {
    for (int i = 0; i < 3; ++i) {
        if (offset[i] > 0)
            po[i] = nextFloatUp(po[i]);
        else if (offset[i] < 0)
            po[i] = nextFloatDown(po[i]);
    }
    return po;
}

// The offset of a ray origin off the surface: n scaled by the error bound pError projected on it.
inline Vec3 originOffset(const Vec3& pError, const Vec3& n) { return n * dot(abs(n), pError); }

// p: the computed surface point, pError: per-axis absolute error bound of p,
// n: geometric normal (any length), w: direction of the ray to spawn.
inline Vec3 offsetRayOrigin(const Vec3& p, const Vec3& pError, const Vec3& n, const Vec3& w) {
    Vec3 offset = originOffset(pError, n);
    if (dot(w, n) < 0) offset = -offset;
    return roundAway(p + offset, offset);
}

// offsetRayOrigin's two answers for one point: `above` for every w with w·n ≥ 0, `below` for
// every w with w·n < 0 (p − offset is p + (−offset) bit for bit).
struct OffsetOrigins {
    Vec3 above, below;

    const Vec3& toward(const Vec3& w, const Vec3& n) const { return dot(w, n) < 0 ? below : above; }
};
inline OffsetOrigins offsetRayOrigins(const Vec3& p, const Vec3& pError, const Vec3& n) {
    const Vec3 offset = originOffset(pError, n);
    return {roundAway(p + offset, offset), roundAway(p - offset, -offset)};
}

}  // namespace penumbra
