#include "integrator/direct_lighting.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "math/hash.h"
#include "math/sobol2d.h"

namespace penumbra {

// One stream of light samples: points of its own Owen-scrambled Sobol' sequence over the
// light's (u, v) square, with the running sum of estimates and the per-channel range of the
// light reaching the point (Le·V) that the seed's stopping criterion looks at.
struct LightStream {
    explicit LightStream(uint64_t streamSeed) : seed(streamSeed) {}

    uint64_t seed;
    int count = 0;
    Color sum;
    Color seenMin{INFINITY, INFINITY, INFINITY};
    Color seenMax{0, 0, 0};

    // (max − min)/(max + min) on any of R, G, B: the seed's measure of disagreement.
    float contrast() const {
        float c = 0;
        for (int k = 0; k < 3; ++k) {
            const float sum2 = seenMax[k] + seenMin[k];
            if (sum2 > 0) c = std::max(c, (seenMax[k] - seenMin[k]) / sum2);
        }
        return c;
    }
    Color mean() const { return count > 0 ? sum / float(count) : Color(); }
};

namespace {

// Samples wanted for one stream: [stream.count, end).
struct SampleRange {
    LightStream* stream;
    int end;
};

// Adds the samples of every range, tracing their shadow rays together in batches so one
// Embree packet call serves both streams of a light.
void extend(std::initializer_list<SampleRange> ranges, const Light& light, const Accel& accel, const SurfaceHit& hit,
            const Brdf& brdf, ShadowScratch& scratch, int& shadowRays) {
    int pending = 0, traced = 0;
    auto flush = [&] {
        if (traced > 0) accel.occluded(scratch.rays, traced, scratch.blocked);
        shadowRays += traced;
        for (int i = 0; i < pending; ++i) {
            LightStream& stream = *scratch.stream[i];
            const int slot = scratch.slot[i];
            const bool visible = slot >= 0 && !scratch.blocked[slot];
            const Color seen = visible ? scratch.arriving[i] : Color();
            stream.seenMin = min(stream.seenMin, seen);
            stream.seenMax = max(stream.seenMax, seen);
            if (visible) stream.sum += scratch.unoccluded[i];
            ++stream.count;
        }
        pending = traced = 0;
    };
    for (const SampleRange& range : ranges) {
        for (int index = range.stream->count; index < range.end; ++index) {
            float u, v;
            sobol2D(uint32_t(index), range.stream->seed, u, v);
            const LightSample ls = light.sample(hit.p, u, v);
            const Color f = brdf.eval(hit.ns, hit.wo, ls.wi);
            const Color unoccluded = f * ls.weight * std::abs(dot(hit.ns, ls.wi));
            scratch.stream[pending] = range.stream;
            scratch.unoccluded[pending] = unoccluded;
            scratch.arriving[pending] = ls.Le;
            scratch.slot[pending] = -1;
            if (!unoccluded.isBlack()) {  // else the light is behind the surface or shows its back
                Ray& ray = scratch.rays[traced];
                ray.o = hit.spawnOrigin(ls.wi);
                ray.d = ls.pLight - ray.o;  // t = 1 at the light; emitters never block shadow rays
                ray.tMin = 0;
                ray.tMax = 1;
                scratch.slot[pending] = traced++;
            }
            if (++pending == ShadowScratch::kBatch) flush();
        }
    }
    flush();
}

// The seed's adaptive shadow sampling, made unbiased by a cross-decision:
// the samples come in two independent streams A and B. Each first takes min/2 pilot samples.
// Whether A is extended to max/2 samples is decided by B's pilot contrast, and vice versa.
// Every sample is uniform over the light (Owen scrambling) and independent of the other
// stream, so the number of samples in A is independent of A's values; the mean of A is then
// an unbiased estimate for every possible count, hence unbiased overall, and so is the
// average of the two stream means. (Deciding A's count from A's own samples — the seed's
// rule taken literally — would correlate count and values and bias the result.)
Color estimateAreaLight(const Light& light, const Accel& accel, const SurfaceHit& hit, const Brdf& brdf,
                        const ShadowSampling& sampling, uint64_t lightKey, ShadowScratch& scratch, int& shadowRays) {
    const int pilot = sampling.minSamples / 2;
    const int full = sampling.maxSamples / 2;
    LightStream a(hashWords(lightKey, 0xA)), b(hashWords(lightKey, 0xB));
    extend({{&a, pilot}, {&b, pilot}}, light, accel, hit, brdf, scratch, shadowRays);
    const bool extendA = b.contrast() > sampling.tolerance;
    const bool extendB = a.contrast() > sampling.tolerance;
    extend({{&a, extendA ? full : pilot}, {&b, extendB ? full : pilot}}, light, accel, hit, brdf, scratch, shadowRays);
    return (a.mean() + b.mean()) * 0.5f;
}

Color estimateDeltaLight(const Light& light, const Accel& accel, const SurfaceHit& hit, const Brdf& brdf,
                         int& shadowRays) {
    const LightSample ls = light.sample(hit.p, 0, 0);
    const Color contribution = brdf.eval(hit.ns, hit.wo, ls.wi) * ls.weight * std::abs(dot(hit.ns, ls.wi));
    if (contribution.isBlack()) return {};
    Ray ray;
    ray.o = hit.spawnOrigin(ls.wi);
    ray.d = ls.pLight - ray.o;
    ray.tMin = 0;
    ray.tMax = 1;
    ++shadowRays;
    return accel.occluded(ray) ? Color() : contribution;
}

}  // namespace

DirectLightingResult estimateDirectLighting(const RenderScene& scene, const Accel& accel, const SurfaceHit& hit,
                                            const Brdf& brdf, const ShadowSampling& sampling,
                                            uint64_t sampleKey, ShadowScratch& scratch) {
    DirectLightingResult result;
    for (size_t l = 0; l < scene.lights.size(); ++l) {
        const Light& light = *scene.lights[l];
        result.radiance += light.isDelta()
                               ? estimateDeltaLight(light, accel, hit, brdf, result.shadowRays)
                               : estimateAreaLight(light, accel, hit, brdf, sampling, hashWords(sampleKey, l),
                                                   scratch, result.shadowRays);
    }
    return result;
}

}  // namespace penumbra
