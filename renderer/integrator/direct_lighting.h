// Direct illumination of a shading point from every light (Whitted-style: no indirect
// diffuse), through the non-delta lobes of its Bsdf. For each light the estimate is
// Σ f(wo, wi)·|cos θi|·Le/pdf·V over its samples, kept per lobe.
// With a split, each light's estimate is also kept per lobe type (the beauty is unchanged, bit
// for bit: its sums are the same). Point lights take one shadow ray. Quad lights take adaptive, stratified shadow rays
// (see estimateAreaLight in the .cpp for the sampling scheme and why it is unbiased).
#pragma once

#include <cstdint>

#include "accel/accel.h"
#include "core/stats.h"
#include "materials/bsdf.h"
#include "math/color.h"
#include "scene/render_scene.h"

namespace penumbra {

struct LightStream;

// Working memory for batched shadow rays, owned by one tile task and reused for every
// shading point, so the hot path never allocates or clears arrays.
struct ShadowScratch {
    static constexpr int kBatch = 32;  // enough for two full 16-wide Embree packets
    float u[kBatch], v[kBatch];
    LightStream* stream[kBatch];
    LightSample samples[kBatch];
    Vec3 wi[kBatch];                              // a sample's direction, contiguous for Lobe::weightedF
    Color weight[kBatch];                         // |cos θi|·Le/pdf of a sample
    Color contribution[Bsdf::kMaxLobes][kBatch];  // f·|cos|·Le/pdf per lobe, if the ray is not blocked
    int slot[kBatch];                       // ray index of a sample, -1 when it needs no ray
    Ray rays[kBatch];
    uint8_t blocked[kBatch];
};

// One light's part of the estimate, split for the compositing AOVs (integrator/layers.h).
struct LightSplit {
    Color byType[2];   // through the diffuse and the glossy lobes (indexed by LobeType)
    Color unshadowed;  // all lobes without visibility: the closed form where the ratio estimator used one
};

// Where estimateDirectLighting puts its split: perLight[l] for scene.lights[l]; unshadowed only
// when wanted (it costs a sum per sample).
struct DirectSplit {
    LightSplit* perLight;
    bool unshadowed;
};

struct DirectLightingResult {
    Color radiance;         // reflected radiance toward wo, W·sr⁻¹·m⁻²
    int shadowRays = 0;     // rays traced for this estimate
};

// kSplit: with the split (instantiated for both; the beauty-only one has no trace of it).
template <bool kSplit = false>
DirectLightingResult estimateDirectLighting(const RenderScene& scene, const Accel& accel, const SurfaceHit& hit,
                                            const Bsdf& bsdf, const ShadowSampling& sampling,
                                            uint64_t sampleKey, ShadowScratch& scratch,
                                            const DirectSplit* split = nullptr);

}  // namespace penumbra
