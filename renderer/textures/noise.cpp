// Lattice noise: the seeded permutation, the cell decomposition and the one-pass
// value-and-gradient evaluation shared by gradient and value noise (formulas in noise.h).
#include "textures/noise.h"

#include <cmath>
#include <utility>

#include "math/hash.h"

namespace penumbra {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Tags the permutation's hash stream, so another consumer of the same scene seed
// (a sampler, another pattern kind) never draws the same numbers.
constexpr uint64_t kPermutationStream = 0x6e6f6973652d7065ull;  // "noise-pe"

// Cube-edge gradients, ordered so that h mod 12 (which picks indices 0..3 for 22 of the 256
// hash values and the others for 21) still gives g and −g the same weight: 0↔3, 1↔2, 4↔7,
// 5↔6, 8↔11, 9↔10 are opposite pairs, so no direction is favoured over its opposite.
// In double, as the blend uses them (small integers: the same values the float table had, without
// a conversion per use).
constexpr double kGradients[12][3] = {
    {1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0},  //
    {1, 0, 1}, {-1, 0, 1}, {1, 0, -1}, {-1, 0, -1},  //
    {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1},
};

struct LatticeCoord {
    int cell;  // ⌊x⌋ mod 256, in [0,256)
    float t;   // x − ⌊x⌋, in [0,1)
};

LatticeCoord latticeCoord(float x) {
    // Floats of magnitude ≥ 2^31 are multiples of 256 (their ulp is ≥ 256): a lattice point
    // of cell 0 mod the period. This also keeps the int64 conversion below defined.
    if (!(std::abs(x) < 0x1p31f)) return {0, 0.0f};
    const float xFloor = std::floor(x);
    return {int(int64_t(xFloor) & (PerlinNoise::kPeriod - 1)), x - xFloor};
}

struct Fade {
    double s, ds;  // s(t) and s′(t)
};

// s′ only when asked for: the sine of the cosine weight is not free.
Fade fade(double t, Interpolation interpolation, bool withSlope) {
    if (interpolation == Interpolation::Quintic) {
        // s = 6t⁵ − 15t⁴ + 10t³: s′ and s″ vanish at 0 and 1, so the noise is C² across cells.
        return {t * t * t * (t * (t * 6.0 - 15.0) + 10.0), withSlope ? 30.0 * t * t * (t * (t - 2.0) + 1.0) : 0.0};
    }
    // The origin text's cosine weight: C¹ across cells (s′ = 0 at 0 and 1, but s″ jumps).
    return {0.5 * (1.0 - std::cos(kPi * t)), withSlope ? 0.5 * kPi * std::sin(kPi * t) : 0.0};
}

}  // namespace

PerlinNoise::PerlinNoise(uint64_t seed, Interpolation interpolation) : seed_(seed), interpolation_(interpolation) {
    for (int i = 0; i < kPeriod; ++i) perm_[size_t(i)] = uint8_t(i);
    // Fisher–Yates, each draw a pure function of (seed, position). The modulo bias of a
    // 64-bit hash reduced to ≤ 256 values is below 2^-56: immaterial.
    for (int i = kPeriod - 1; i > 0; --i) {
        const uint64_t j = hashWords(seed, kPermutationStream, uint64_t(i)) % uint64_t(i + 1);
        std::swap(perm_[size_t(i)], perm_[size_t(j)]);
    }
    for (int i = 0; i < kPeriod; ++i) perm_[size_t(kPeriod + i)] = perm_[size_t(i)];
    for (size_t i = 0; i < perm_.size(); ++i) gradientOf_[i] = uint8_t(perm_[i] % 12);
}

float PerlinNoise::noise(const Vec3& p) const { return evaluate(p, LatticeShift(), nullptr); }

Vec3 PerlinNoise::gradient(const Vec3& p) const {
    Vec3 g;
    evaluate(p, LatticeShift(), &g);
    return g;
}

float PerlinNoise::evaluate(const Vec3& p, const LatticeShift& k, Vec3* gradientOut) const {
    if (!isFinite(p)) {
        if (gradientOut) *gradientOut = Vec3();
        return 0.0f;
    }
    LatticeCoord cx = latticeCoord(p.x), cy = latticeCoord(p.y), cz = latticeCoord(p.z);
    cx.cell = (cx.cell + k.x) & (kPeriod - 1);
    cy.cell = (cy.cell + k.y) & (kPeriod - 1);
    cz.cell = (cz.cell + k.z) & (kPeriod - 1);
    const bool isGradientNoise = interpolation_ == Interpolation::Quintic;

    // Perlin's nested lookups for the eight corners at once, h = perm[perm[perm[i] + j] + k]:
    // the doubled table absorbs every "+ 1" (indices stay ≤ 511), so nothing needs a wrap.
    const int a = perm_[size_t(cx.cell)], b = perm_[size_t(cx.cell + 1)];
    const int aa = perm_[size_t(a + cy.cell)], ab = perm_[size_t(a + cy.cell + 1)];
    const int ba = perm_[size_t(b + cy.cell)], bb = perm_[size_t(b + cy.cell + 1)];
    // Corner c = dx + 2·dy + 4·dz; for gradient noise the last lookup gives h mod 12 directly.
    const uint8_t* last = isGradientNoise ? gradientOf_.data() : perm_.data();
    const int h[8] = {last[aa + cz.cell],     last[ba + cz.cell],     last[ab + cz.cell],     last[bb + cz.cell],
                      last[aa + cz.cell + 1], last[ba + cz.cell + 1], last[ab + cz.cell + 1], last[bb + cz.cell + 1]};

    // The blend runs in double: its terms cancel (corner values up to ±2, coefficients up to
    // ±8), and in float that rounding (~1e-6) would dominate finite differences of the noise
    // at small steps. In double the returned float is within an ulp of the exact value.
    const double tx = cx.t, ty = cy.t, tz = cz.t;
    // Corner values n[c] and, for gradient noise, their gradients g[c].
    double n[8];
    const double* g[8];
    for (int c = 0; c < 8; ++c) {
        if (isGradientNoise) {
            g[c] = kGradients[h[c]];
            n[c] = g[c][0] * (tx - (c & 1)) + g[c][1] * (ty - ((c >> 1) & 1)) + g[c][2] * (tz - (c >> 2));
        } else {
            n[c] = (2 * h[c] + 1) * (1.0 / 256.0) - 1.0;
        }
    }

    const bool wantGradient = gradientOut != nullptr;
    const Fade fx = fade(tx, interpolation_, wantGradient), fy = fade(ty, interpolation_, wantGradient),
               fz = fade(tz, interpolation_, wantGradient);
    const double u = fx.s, v = fy.s, w = fz.s;
    // The trilinear blend written as a polynomial in (u, v, w), so its partial derivatives
    // (needed for the gradient) are read off the same coefficients.
    const double k0 = n[0];
    const double k1 = n[1] - n[0];
    const double k2 = n[2] - n[0];
    const double k3 = n[4] - n[0];
    const double k4 = n[3] - n[2] - n[1] + n[0];
    const double k5 = n[6] - n[4] - n[2] + n[0];
    const double k6 = n[5] - n[4] - n[1] + n[0];
    const double k7 = n[7] - n[6] - n[5] - n[3] + n[4] + n[2] + n[1] - n[0];
    const double value = k0 + k1 * u + k2 * v + k3 * w + k4 * u * v + k5 * v * w + k6 * w * u + k7 * u * v * w;

    if (gradientOut) {
        double gx = fx.ds * (k1 + k4 * v + k6 * w + k7 * v * w);
        double gy = fy.ds * (k2 + k5 * w + k4 * u + k7 * w * u);
        double gz = fz.ds * (k3 + k6 * u + k5 * v + k7 * u * v);
        if (isGradientNoise) {
            // Each corner's term g·(t − c) also varies linearly in p: add Σ w_c g_c.
            for (int c = 0; c < 8; ++c) {
                const double wc = ((c & 1) ? u : 1.0 - u) * ((c & 2) ? v : 1.0 - v) * ((c & 4) ? w : 1.0 - w);
                gx += wc * g[c][0];
                gy += wc * g[c][1];
                gz += wc * g[c][2];
            }
        }
        *gradientOut = Vec3(float(gx), float(gy), float(gz));
    }
    return float(value);
}

}  // namespace penumbra
