// Lobe: one non-delta part of a BSDF at one hit — textures evaluated, frame fixed — that direct
// lighting evaluates against light samples. Directions are unit and point away from the surface
// (wo toward the viewer, wi toward the light); the shading normal ns faces wo.
//  - f(wo, wi): the BSDF value, sr⁻¹, without the cosine; weightedF(wo, n, count, wi, weight,
//    values) the same for a batch of directions as direct lighting's integrand, each value times
//    its weight and cosine to the normal n (values[i] = f(wo, wi[i])·(weight[i]·|n·wi[i]|)), in
//    arrays per component (math/batch.h): one virtual call per lobe and batch of light samples,
//    not one per shadow sample, and one loop (no pass of its own for the cosine) that vectorises
//    where the value does. A concrete lobe derives from LobeOf<itself> and writes its value once,
//    inline.
//  - sample(wo, u1, u2, wi) draws wi from (u1, u2) ∈ [0,1)² with density pdf(wo, wi) per unit
//    solid angle (for tests and for transport that bounces off lobes; Whitted transport
//    itself samples only lights).
//  - The closed form, where the lobe has one: f = scale() · g(wi) for a shape g whose integral
//    ∫ g(ω)·max(0, ns·ω) dω over a polygon seen from p (sr) polygonIntegral computes exactly
//    (math/polygon_moments.h). Times a light's radiance it is the lobe's unshadowed light
//    from that polygon, which the ratio estimator scales by the visibility it samples.
// type() says which kind of light the lobe reflects, for transport and compositing passes.
// Lobes live inside a Bsdf's own storage (materials/bsdf.h): trivially destructible, at most
// Bsdf::kLobeBytes, never deleted through this class.
#pragma once

#include <cmath>
#include <cstdint>

#include "math/batch.h"
#include "math/color.h"
#include "math/vec3.h"

namespace penumbra {

enum class LobeType : uint8_t { Diffuse, Glossy };

class Lobe {
  public:
    LobeType type() const { return type_; }

    virtual Color f(const Vec3& wo, const Vec3& wi) const = 0;
    // count ≤ kSampleBatch.
    virtual void weightedF(const Vec3& wo, const Vec3& n, int count, const Vec3Batch& wi, const ColorBatch& weight,
                           ColorBatch& values) const = 0;
    virtual float pdf(const Vec3& wo, const Vec3& wi) const = 0;
    // False when (u1, u2) maps to no direction above the surface.
    virtual bool sample(const Vec3& wo, float u1, float u2, Vec3& wi) const = 0;

    virtual Color scale() const = 0;
    // False when the lobe has no closed form (then callers keep their sampled estimate).
    virtual bool polygonIntegral(const Vec3& p, const Vec3d* vertices, int count, double& integral) const {
        return false;
    }

  protected:
    explicit Lobe(LobeType type) : type_(type) {}
    ~Lobe() = default;

  private:
    LobeType type_;
};

// The batch loop of lobe L's weightedF, compiled for AVX2 too (the default batch of 8 light
// samples in one step) and picked for the CPU when the program is loaded; no "fma" among the
// targets, so every lane has the scalar code's bits. The batches are distinct (__restrict) and
// the lobe and directions copies, so the lobe's constants stay in registers.
template <typename L>
PENUMBRA_TARGET_CLONES("avx2", "default") void weightedValues(const L& lobeIn, const Vec3& woIn, const Vec3& nIn,
                                                              int count, const Vec3Batch& __restrict wi,
                                                              const ColorBatch& __restrict weight,
                                                              ColorBatch& __restrict values) {
    const L lobe = lobeIn;
    const Vec3 wo = woIn, n = nIn;
    for (int i = 0; i < count; ++i) {
        const Color f = lobe.value(wo, wi[i]);
        const float cosine = std::abs(n.x * wi.x[i] + n.y * wi.y[i] + n.z * wi.z[i]);
        values.r[i] = f.r * (weight.r[i] * cosine);
        values.g[i] = f.g * (weight.g[i] * cosine);
        values.b[i] = f.b * (weight.b[i] * cosine);
    }
}

// The per-direction and batched f of lobe L from L's inline `Color value(wo, wi) const`, so the
// batch loop calls it directly (inlined) and both forms give the same bits.
template <typename L>
class LobeOf : public Lobe {
  public:
    Color f(const Vec3& wo, const Vec3& wi) const final { return self().value(wo, wi); }
    void weightedF(const Vec3& wo, const Vec3& n, int count, const Vec3Batch& wi, const ColorBatch& weight,
                   ColorBatch& values) const final {
        weightedValues(self(), wo, n, count, wi, weight, values);
    }

  protected:
    using Lobe::Lobe;

  private:
    const L& self() const { return static_cast<const L&>(*this); }
};

}  // namespace penumbra
