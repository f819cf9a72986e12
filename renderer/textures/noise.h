// PerlinNoise: a seeded, smooth pseudo-random scalar field n(p) over 3D texture space, the
// "Noise" of RTNoise.cpp in the origin text, and the source of every noise-based pattern.
// p is unitless (lattice units: the random values sit on the integer lattice, so features are
// about one unit across); scale p with the texture transform, not here.
//
// Both kinds share one lattice hash: a 256-entry permutation `perm` of 0..255, shuffled from the
// seed alone (Fisher–Yates driven by the counter-based hash of math/hash.h, so no global state
// and no RNG object), and h(i,j,k) = perm[perm[perm[i mod 256] + j mod 256] + k mod 256].
// Hence n is periodic with period 256 along each axis. Let t = p − ⌊p⌋ (the position in the
// lattice cell) and, for the eight corners c ∈ {0,1}³, w_c(t) = Π_a (c_a ? s(t_a) : 1 − s(t_a)).
//
//   Interpolation::Quintic — gradient noise (Perlin 2002, "Improving Noise"):
//     n(p) = Σ_c w_c(t) · g_h(c)·(t − c),  s(t) = 6t⁵ − 15t⁴ + 10t³,
//     g one of the 12 cube-edge vectors (±1,±1,0), (±1,0,±1), (0,±1,±1), chosen by h mod 12.
//     n = 0 at every lattice point. Bound: |n| ≤ kGradientNoiseBound = 1.0364, the supremum of
//     Σ_c w_c(t)·max_g |g·(t − c)| over the cell (numerically maximised; reached near
//     t = (0.4815, 0.6447, 0.5) when all eight corners pick their best gradient), so it holds
//     for every seed. Its mean over a period is exactly 0 for every seed: each corner's term
//     g·(p − c) is odd about c while its weight is even.
//   Interpolation::Cosine — value noise, the origin text's scheme: the lattice value
//     v(c) = (2h + 1)/256 − 1 (the 256 hash values spread evenly over (−1,1)), blended with
//     the cosine weight s(t) = (1 − cos πt)/2. |n| ≤ 255/256 < 1 (a convex combination of
//     lattice values). Over a period every hash value occurs equally often (perm is a
//     bijection), so the lattice values, and hence n, average exactly 0.
//
// gradient(p) is the analytic ∇n: with ∂w_c/∂t_a from s′ (30t²(t−1)² or (π/2)·sin πt) and, for
// gradient noise, the corner's own linear term: ∇n = Σ_c [∇w_c · n_c + w_c · g_c].
// Non-finite p gives n = 0 and ∇n = 0. Immutable after construction; safe from any thread.
#pragma once

#include <array>
#include <cstdint>

#include "math/vec3.h"

namespace penumbra {

// An integer lattice vector (any ints; only their value mod kPeriod matters).
struct LatticeShift {
    int x = 0, y = 0, z = 0;
};

enum class Interpolation {
    Quintic,  // gradient noise with Perlin's quintic fade; zero on the lattice
    Cosine,   // value noise with cosine interpolation, as the origin text
};

class PerlinNoise {
  public:
    static constexpr int kPeriod = 256;
    static constexpr float kGradientNoiseBound = 1.0364f;
    static constexpr float kValueNoiseBound = 255.0f / 256.0f;

    explicit PerlinNoise(uint64_t seed, Interpolation interpolation = Interpolation::Quintic);

    float noise(const Vec3& p) const;
    Vec3 gradient(const Vec3& p) const;
    // Both at once, for about the cost of gradient(p) alone.
    float noiseAndGradient(const Vec3& p, Vec3& gradient) const { return evaluate(p, LatticeShift(), &gradient); }
    // n(p + k) and its gradient for an integer lattice vector k, exactly: k shifts the cell
    // index (mod the period), so a far-away sample point costs no precision in p.
    float noise(const Vec3& p, const LatticeShift& k) const { return evaluate(p, k, nullptr); }
    float noiseAndGradient(const Vec3& p, const LatticeShift& k, Vec3& gradient) const {
        return evaluate(p, k, &gradient);
    }

    // The bound on |noise(p)| for this kind of noise, for every seed and every p.
    float bound() const { return interpolation_ == Interpolation::Quintic ? kGradientNoiseBound : kValueNoiseBound; }
    Interpolation interpolation() const { return interpolation_; }
    uint64_t seed() const { return seed_; }

    // The lattice hash h(i,j,k) ∈ [0,256), with i, j, k already reduced to [0,256).
    int latticeHash(int i, int j, int k) const { return perm_[perm_[perm_[i] + j] + k]; }

  private:
    // Value and (when `gradientOut` is not null) gradient in one pass: they share every term.
    float evaluate(const Vec3& p, const LatticeShift& k, Vec3* gradientOut) const;

    uint64_t seed_;
    Interpolation interpolation_;
    // Twice the permutation, so perm_[perm_[i] + j] needs no wrap.
    std::array<uint8_t, 2 * kPeriod> perm_;
    // perm_[i] mod 12, the gradient the last lookup picks (gradient noise): a table, where the
    // modulo cost a multiply and shifts per corner (callgrind: a fifth of evaluate's instructions).
    std::array<uint8_t, 2 * kPeriod> gradientOf_;
};

}  // namespace penumbra
