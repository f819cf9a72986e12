// Light: an emitter the integrator samples with shadow rays.
// sample() picks, for the receiving point pRef, one point pLight on the light per 2D sample
// (u[i], v[i]) ∈ [0,1)², and returns the radiance Le that arrives along wi if nothing blocks
// it, plus `weight` = Le / pdf(wi) (pdf with respect to solid angle at pRef), so the
// direct-light estimate of a sample is f(wo, wi) · |cos θi| · weight · visibility. Samples
// come in batches, one array per component (LightSamples), so that per-point set-up (a
// spherical rectangle) is done once per batch and the per-sample arithmetic runs lanes at once.
// Delta lights (points) ignore (u, v) and need exactly one sample (sampleDelta).
// emittingPolygon() gives, for a light that is a polygon of constant radiance, that polygon
// as seen from p (no vertices when p is behind its emitting side) and its radiance: what a
// lobe's closed form (materials/lobe.h) integrates for the ratio estimator.
// New lights derive from this class in their own file in lights/ and get a parser entry
// in scene/registry.cpp.
#pragma once

#include "math/batch.h"
#include "math/color.h"
#include "math/vec3.h"

namespace penumbra {

struct EmitterPolygon {
    static constexpr int kMaxVertices = 8;
    Vec3d vertices[kMaxVertices];
    int count = 0;
    Color radiance;
};

struct LightSample {
    Vec3 pLight;     // the sampled point on the light (shadow-ray target)
    Vec3 wi;         // unit direction from pRef toward pLight
    Color Le;        // radiance arriving along wi when unoccluded
    Color weight;    // Le / pdf(wi), W·m⁻² per unit cosine; zero when pRef sees the back
};

// Up to kMax LightSamples, lane i of each array being sample i's.
struct LightSamples {
    static constexpr int kMax = kSampleBatch;
    Vec3Batch pLight, wi;
    ColorBatch Le, weight;

    LightSample operator[](int i) const { return {pLight[i], wi[i], Le[i], weight[i]}; }
    void set(int i, const LightSample& s) {
        pLight.set(i, s.pLight);
        wi.set(i, s.wi);
        Le.set(i, s.Le);
        weight.set(i, s.weight);
    }
};

class Light {
  public:
    virtual ~Light() = default;
    virtual bool isDelta() const = 0;
    // count ≤ LightSamples::kMax.
    virtual void sample(const Vec3& pRef, int count, const float* u, const float* v, LightSamples& out) const = 0;
    // A delta light's one sample, as sample() gives it for any (u, v): the point light's shadow
    // ray is one scalar sample per shading point, which the batch of kMax lanes only slowed.
    virtual LightSample sampleDelta(const Vec3& pRef) const {
        LightSamples samples;
        const float none = 0;
        sample(pRef, 1, &none, &none, samples);
        return samples[0];
    }
    // False when the light is not a constant-radiance polygon.
    virtual bool emittingPolygon(const Vec3& p, EmitterPolygon& out) const { return false; }
    // Radiance leaving the light's surface toward a viewer in direction wo (unit, pointing
    // away from the light); only lights with a surface (not points) can be seen.
    virtual Color emitted(const Vec3& wo) const = 0;
};

}  // namespace penumbra
