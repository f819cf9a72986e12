#include "integrator/direct_lighting.h"

#include <algorithm>
#include <cmath>

#include "math/hash.h"
#include "math/sobol2d.h"

namespace penumbra {

namespace {

// Shadow rays are traced in chunks of this size: big enough for full Embree packets, small
// enough to live on the stack (no per-ray allocation).
constexpr int kChunk = 32;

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

// Adds samples [stream.count, end) of one light to `stream`.
void extend(LightStream& stream, int end, const Light& light, const Accel& accel, const SurfaceHit& hit,
            const Material& material, int& shadowRays) {
    Ray rays[kChunk];
    Color unoccluded[kChunk];  // f·|cos|·weight: the contribution if the ray is not blocked
    Color arriving[kChunk];    // Le: what reaches the point if the ray is not blocked
    uint8_t blocked[kChunk];
    while (stream.count < end) {
        const int n = std::min(kChunk, end - stream.count);
        int traced = 0;
        int slot[kChunk];  // ray index of sample i, or -1 when no ray is needed
        for (int i = 0; i < n; ++i) {
            float u, v;
            sobol2D(uint32_t(stream.count + i), stream.seed, u, v);
            const LightSample ls = light.sample(hit.p, u, v);
            const Color f = material.brdf(hit, hit.wo, ls.wi);
            unoccluded[i] = f * ls.weight * std::abs(dot(hit.ns, ls.wi));
            arriving[i] = ls.Le;
            slot[i] = -1;
            if (unoccluded[i].isBlack()) {
                arriving[i] = Color();  // the light is behind the surface or the light's back
                continue;
            }
            Ray& ray = rays[traced];
            ray.o = hit.spawnOrigin(ls.wi);
            ray.d = ls.pLight - ray.o;  // t = 1 at the light; emitters never block shadow rays
            ray.tMin = 0;
            ray.tMax = 1;
            slot[i] = traced++;
        }
        if (traced > 0) accel.occluded(rays, traced, blocked);
        shadowRays += traced;
        for (int i = 0; i < n; ++i) {
            const bool visible = slot[i] >= 0 && !blocked[slot[i]];
            const Color seen = visible ? arriving[i] : Color();
            stream.seenMin = min(stream.seenMin, seen);
            stream.seenMax = max(stream.seenMax, seen);
            if (visible) stream.sum += unoccluded[i];
        }
        stream.count += n;
    }
}

// The seed's adaptive shadow sampling, made unbiased by a cross-decision:
// the samples come in two independent streams A and B. Each first takes min/2 pilot samples.
// Whether A is extended to max/2 samples is decided by B's pilot contrast, and vice versa.
// Every sample is uniform over the light (Owen scrambling) and independent of the other
// stream, so the number of samples in A is independent of A's values; the mean of A is then
// an unbiased estimate for every possible count, hence unbiased overall, and so is the
// average of the two stream means. (Deciding A's count from A's own samples — the seed's
// rule taken literally — would correlate count and values and bias the result.)
Color estimateAreaLight(const Light& light, const Accel& accel, const SurfaceHit& hit, const Material& material,
                        const ShadowSampling& sampling, uint64_t lightKey, int& shadowRays) {
    const int pilot = sampling.minSamples / 2;
    const int full = sampling.maxSamples / 2;
    LightStream a(hashWords(lightKey, 0xA)), b(hashWords(lightKey, 0xB));
    extend(a, pilot, light, accel, hit, material, shadowRays);
    extend(b, pilot, light, accel, hit, material, shadowRays);
    const bool extendA = b.contrast() > sampling.tolerance;
    const bool extendB = a.contrast() > sampling.tolerance;
    if (extendA) extend(a, full, light, accel, hit, material, shadowRays);
    if (extendB) extend(b, full, light, accel, hit, material, shadowRays);
    return (a.mean() + b.mean()) * 0.5f;
}

Color estimateDeltaLight(const Light& light, const Accel& accel, const SurfaceHit& hit, const Material& material,
                         int& shadowRays) {
    const LightSample ls = light.sample(hit.p, 0, 0);
    const Color contribution = material.brdf(hit, hit.wo, ls.wi) * ls.weight * std::abs(dot(hit.ns, ls.wi));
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
                                            const Material& material, const ShadowSampling& sampling,
                                            uint64_t sampleKey) {
    DirectLightingResult result;
    for (size_t l = 0; l < scene.lights.size(); ++l) {
        const Light& light = *scene.lights[l];
        result.radiance += light.isDelta()
                               ? estimateDeltaLight(light, accel, hit, material, result.shadowRays)
                               : estimateAreaLight(light, accel, hit, material, sampling, hashWords(sampleKey, l),
                                                   result.shadowRays);
    }
    return result;
}

}  // namespace penumbra
