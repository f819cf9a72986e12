// Direct illumination of a shading point from every light (Whitted-style: no indirect
// diffuse), through the non-delta lobes of its Bsdf. For each light the estimate is
// Σ f(wo, wi)·|cos θi|·Le/pdf·V over its samples, kept per lobe.
// With a split, each light's estimate is also kept per lobe type (the beauty is unchanged, bit
// for bit: its sums are the same). Point lights take one shadow ray. Quad lights take adaptive, stratified shadow rays
// (see estimateAreaLight in the .cpp for the sampling scheme and why it is unbiased).
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "accel/accel.h"
#include "core/stats.h"
#include "geometry/shadow_rays.h"
#include "materials/bsdf.h"
#include "math/color.h"
#include "math/sobol2d.h"
#include "scene/render_scene.h"

namespace penumbra {

struct LightStream;

// What the camera samples of one pixel found so far about one quad light from their first hit
// (render.shadow_samples.reuse): `agreeing` traced estimates in a row at `primitive` saw the
// light all visible (`visible`) or all hidden; −1 once one saw it partly hidden there, which
// keeps every later sample tracing. A sample whose first hit is another primitive starts over.
// The decision to trace is made before the sample's own rays, from earlier samples and a coin
// of its own, so it is independent of what this sample's rays find.
struct LightHistory {
    PrimitiveRef primitive;
    int agreeing = 0;
    bool visible = false;
};

// A quad light's key and its two sample streams' points for one stream key (estimateAreaLight):
// a memo, since a pixel's camera samples that share its light stratification ask for the same
// streams at every first hit (deriving their scrambles takes eight mix64, six where the streams'
// constants fold) and for consecutive blocks of their numbers. Those are then made a chunk of
// samples at a time: one vector call runs many lanes' chains of dependent multiplies (the
// scramble's) side by side, where a shading point's own eight points waited on them (perf: that
// call had ~7 % of the integrator's time for ~2 % of its instructions). A slot's first request
// under a key makes one block (make()), so that keys that do not come back (a sample's own
// stratification, a slot that two keys share in turn) cost about what they did; a chunk stops at
// the pixel's last number.
struct LightPoints {
    static constexpr int kChunk = 32;  // points per stream held at most, a multiple of ScrambledSobol2D::kBlock
    // copy() moves 8 lanes at a time: a fixed size, which compiles to a vector load and store
    // (a loop over blocks became a call of memcpy: callgrind), and a stream's 4 points at the
    // default 8 shadow rays take one.
    static constexpr int kCopyBlock = 8;
    uint64_t streamKey = 0;  // LightSampleKeys::stream
    size_t light = 0;        // the light's index in the scene
    bool valid = false;
    uint64_t lightKey = 0;   // the light's own key, from both
    ScrambledSobol2D a{0}, b{0};
    uint32_t first = 0;  // the numbers held: [first, first + count) of both streams
    int count = 0;
    // Stream A's points in lanes [0, count), B's in [count, 2·count), and room for copy()'s last
    // block (a whole block: both arrays stay 32-byte aligned, as AVX2's loads like them).
    alignas(32) float u[2 * kChunk + kCopyBlock] = {}, v[2 * kChunk + kCopyBlock] = {};

    // Points number, …, number + n − 1 of stream A (stream 0) or B (1) as lanes [0, n) of u and v,
    // for 0 < n ≤ kChunk; lanes up to the end of the last block of kCopyBlock get whatever follows
    // (the caller's arrays have room for it, and the next copy overwrites it). indexEnd: one past
    // the last number the pixel's samples take (LightSampleKeys). Inline: holding the points is
    // most calls' case.
    void copy(int stream, uint32_t number, int n, uint32_t indexEnd, float* __restrict u, float* __restrict v) {
        const int at = hold(number, n, indexEnd) + stream * count;
        copyBlocks(this->u + at, n, u);
        copyBlocks(this->v + at, n, v);
    }
    // Both streams' points number, …, number + n − 1: A's as lanes [0, n), B's as [n, 2n) (the
    // blocks as copy()'s; B's overwrite what follows A's).
    void copyBoth(uint32_t number, int n, uint32_t indexEnd, float* __restrict u, float* __restrict v) {
        const int at = hold(number, n, indexEnd);
        copyBlocks(this->u + at, n, u);
        copyBlocks(this->v + at, n, v);
        copyBlocks(this->u + count + at, n, u + n);
        copyBlocks(this->v + count + at, n, v + n);
    }

    // The light `lightIndex` under stream key `key`: its key and scrambles, and no points yet.
    [[gnu::noinline]] void rekey(uint64_t key, size_t lightIndex);

  private:
    // The offset of `number` in stream A's lanes, its points and the n − 1 after it made first
    // where they are not held. An unsigned difference, so that numbers wrapping past 2³² are
    // held like any others.
    int hold(uint32_t number, int n, uint32_t indexEnd) {
        if (uint64_t(number - first) + uint64_t(n) > uint64_t(count)) [[unlikely]]
            make(number, n, indexEnd);
        return int(number - first);
    }
    static void copyBlocks(const float* __restrict from, int n, float* __restrict to) {
        for (int block = 0;;) {
            std::memcpy(to + block, from + block, sizeof(float) * kCopyBlock);
            block += kCopyBlock;
            if (block >= n) [[likely]]
                break;
        }
    }
    // Both streams' points from `number` up to indexEnd: a block of them (ScrambledSobol2D::points)
    // where the slot's key is new (the next sample's too, at 4 per stream), else a chunk. Never
    // fewer than n (a pixel whose numbers wrap past 2³² could have indexEnd − number small), and
    // rounded up to a half block or whole blocks.
    void make(uint32_t number, int n, uint32_t indexEnd);
};

// Working memory for batched shadow rays, owned by one tile task and reused for every
// shading point, so the hot path never allocates or clears arrays. A batch is kept one array
// per component (math/batch.h) from the light samples to the Embree packet, so that each step
// runs over all its lanes at once.
struct ShadowScratch {
    static constexpr int kBatch = kSampleBatch;  // enough for two full 16-wide Embree packets
    // The batch's light points, with room past it for LightPoints::copy's last block (a whole
    // block: both arrays 32-byte aligned).
    alignas(32) float u[kBatch + LightPoints::kCopyBlock], v[kBatch + LightPoints::kCopyBlock];
    // The batch's samples by stream: runLength[k] consecutive samples of runStream[k], k < runs.
    LightStream* runStream[kBatch];
    int runLength[kBatch];
    int runs = 0;
    LightSamples samples;
    ColorBatch contribution[Bsdf::kMaxLobes];  // f·|cos|·Le/pdf per lobe, if the ray is not blocked
    int32_t contributes[kBatch];  // 1 when any lobe's contribution is not black (then the sample has a ray), else 0
    OffsetOrigins origins;  // the shading point's (SurfaceHit::spawnOrigins), set once for all its lights
    ShadowRays rays;
    uint8_t blocked[kBatch];      // by ray: 1 when blocked
    uint8_t hidden[kBatch];       // by sample, where not every sample has a ray: 1 when it has none or it is blocked
    std::vector<LightHistory> history;  // per light, for the pixel being rendered (reuse on)
    Color unoccluded[2][Bsdf::kMaxLobes];  // streams A's and B's unoccluded sums, where kept (estimateAreaLight)
    // Direct-mapped by (stream key + light index) mod kPointSlots: the last keys seen (a
    // collision only costs a rederivation).
    static constexpr int kPointSlots = 8;
    LightPoints points[kPointSlots];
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

// Which light samples a shading point takes: each quad light's two streams are scrambled by a
// key from `stream` (and the light's index), and their points are numbered from `firstIndex`.
// A camera sample of its own: its own key, from 0. A pixel's samples sharing one stratification:
// the pixel's key, and sample s from s·(rays per stream), so that consecutive samples take
// consecutive blocks of one (0, 2)-sequence. Every point is uniform on the light either way (the
// numbers wrap past 2³² points of one pixel's stream, 2²⁸ samples of 32 rays).
// indexEnd: one past the last number a sample under this key takes (the pixel's last sample's
// end, or the sample's own): how far ahead LightPoints may make points.
struct LightSampleKeys {
    uint64_t stream = 0;
    uint32_t firstIndex = 0;
    uint32_t indexEnd = 0;
};

// `history`: one LightHistory per light of the scene for per-pixel reuse (sampling.reuseProbability < 1),
// or null (every light traces every time).
// kSplit: with the split (instantiated for both; the beauty-only one has no trace of it).
template <bool kSplit = false>
DirectLightingResult estimateDirectLighting(const RenderScene& scene, const Accel& accel, const SurfaceHit& hit,
                                            const Bsdf& bsdf, const ShadowSampling& sampling,
                                            const LightSampleKeys& keys, ShadowScratch& scratch,
                                            const DirectSplit* split = nullptr, LightHistory* history = nullptr);

}  // namespace penumbra
