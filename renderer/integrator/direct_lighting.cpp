#include "integrator/direct_lighting.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "core/check.h"
#include "core/work_counters.h"
#include "math/hash.h"
#include "math/sobol2d.h"

namespace penumbra {

// One lobe's integrand weight Σ f·Le/pdf over a stream's samples, over all of them and over
// those not blocked (the ratio estimator's denominator and numerator).
struct LobeWeight {
    double visible = 0, all = 0;

    void add(float weight, bool isVisible) {
        all += weight;
        if (isVisible) visible += weight;
    }
};

// One stream of light samples: points of its own Owen-scrambled Sobol' sequence over the
// light's (u, v) square. It keeps the visible contributions of each of the Bsdf's lobes, each
// lobe's integrand weight with and without visibility (for the ratio estimator), and the
// per-channel range of the light reaching the point (Le·V) that the seed's stopping criterion
// looks at.
struct LightStream {
    explicit LightStream(uint64_t seed) : points(seed) {}

    ScrambledSobol2D points;
    int count = 0;
    Color visible[Bsdf::kMaxLobes];
    Color* unoccluded = nullptr;  // per lobe, every sample's contribution, blocked or not: only when split
    LobeWeight weight[Bsdf::kMaxLobes];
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
    float inverseCount() const { return count > 0 ? 1.0f / float(count) : 0.0f; }
};

namespace {

// Samples wanted for one stream: [stream.count, end).
struct SampleRange {
    LightStream* stream;
    int end;
};

float channelSum(const Color& c) { return c.r + c.g + c.b; }

// Adds the samples of every range: light points for a whole batch at once, then their shadow
// rays together, so one Embree packet call serves both streams of a light. The contrast is kept
// only for the adaptive rule and the lobe weights only for the ratio estimator: per shadow ray,
// a setting that is off costs nothing; so does the split (kSplit), compiled out where unused.
template <bool kSplit>
void extend(std::initializer_list<SampleRange> ranges, const Light& light, const Accel& accel, const SurfaceHit& hit,
            const Bsdf& bsdf, const ShadowSampling& sampling, ShadowScratch& scratch, int& shadowRays) {
    const bool keepContrast = sampling.minSamples < sampling.maxSamples;
    const bool keepWeights = sampling.ratioEstimator;
    const int lobes = bsdf.lobeCount();
    int pending = 0;
    // offsetRayOrigin depends on w only through the side of ng it points to: two origins
    // serve every shadow ray of this point.
    const Vec3 originAbove = hit.spawnOrigin(hit.ng), originBelow = hit.spawnOrigin(-hit.ng);
    auto flush = [&] {
        light.sample(hit.p, pending, scratch.u, scratch.v, scratch.samples);
        for (int i = 0; i < pending; ++i) {
            const LightSample& ls = scratch.samples[i];
            scratch.wi[i] = ls.wi;
            scratch.weight[i] = ls.weight * std::abs(dot(hit.ns, ls.wi));
        }
        for (int l = 0; l < lobes; ++l)
            bsdf.lobe(l).weightedF(hit.wo, pending, scratch.wi, scratch.weight, scratch.contribution[l]);
        int traced = 0;
        for (int i = 0; i < pending; ++i) {
            const LightSample& ls = scratch.samples[i];
            bool contributes = false;
            for (int l = 0; l < lobes; ++l) contributes = contributes || !scratch.contribution[l][i].isBlack();
            scratch.slot[i] = -1;
            if (!contributes) continue;  // behind the surface or the light
            Ray& ray = scratch.rays[traced];
            ray.o = dot(ls.wi, hit.ng) < 0 ? originBelow : originAbove;
            ray.d = ls.pLight - ray.o;  // t = 1 at the light; emitters never block shadow rays
            ray.tMin = 0;
            ray.tMax = 1;
            ray.leaving = hit.primitive;
            scratch.slot[i] = traced++;
        }
        if (traced > 0) accel.occluded(scratch.rays, traced, scratch.blocked);
        shadowRays += traced;
        for (int i = 0; i < pending; ++i) {
            LightStream& stream = *scratch.stream[i];
            const bool visible = scratch.slot[i] >= 0 && !scratch.blocked[scratch.slot[i]];
            ++stream.count;
            if (keepContrast) {
                const Color seen = visible ? scratch.samples[i].Le : Color();
                stream.seenMin = min(stream.seenMin, seen);
                stream.seenMax = max(stream.seenMax, seen);
            }
            if (visible)
                for (int l = 0; l < lobes; ++l) stream.visible[l] += scratch.contribution[l][i];
            if constexpr (kSplit)
                if (stream.unoccluded && scratch.slot[i] >= 0)
                    for (int l = 0; l < lobes; ++l) stream.unoccluded[l] += scratch.contribution[l][i];
            if (keepWeights)
                for (int l = 0; l < lobes; ++l) stream.weight[l].add(channelSum(scratch.contribution[l][i]), visible);
        }
        pending = 0;
    };
    for (const SampleRange& range : ranges)
        for (int index = range.stream->count; index < range.end; ++index) {
            DCHECK_LT(pending, ShadowScratch::kBatch);
            range.stream->points.point(uint32_t(index), scratch.u[pending], scratch.v[pending]);
            scratch.stream[pending] = range.stream;
            if (++pending == ShadowScratch::kBatch) flush();
        }
    if (pending > 0) flush();
}

// The fraction of the unshadowed light of the lobes [first, last) that the two streams found
// visible, Σ f·Le·V/pdf / Σ f·Le/pdf over both; negative when no sample saw those lobes at all.
double visibleFraction(const LightStream& a, const LightStream& b, int first, int last) {
    double all = 0, visible = 0;
    for (int l = first; l < last; ++l) {
        all += a.weight[l].all * a.inverseCount() + b.weight[l].all * b.inverseCount();
        visible += a.weight[l].visible * a.inverseCount() + b.weight[l].visible * b.inverseCount();
    }
    return all > 0 ? visible / all : -1.0;
}

// The estimate from the two streams. Plain Monte Carlo: per lobe, the average of the streams'
// means of visible contributions. Ratio (Heitz, Hill, McGuire 2018): per lobe with a closed form
// over the light's polygon (Lambert's formula for a diffuse lobe, Arvo's moment for a Phong one;
// materials/lobe.h), its unshadowed light times the fraction of it the samples found visible —
// the same samples in numerator and denominator, so lit and umbra points get no noise at all.
// It is a ratio of estimates: consistent, with a bias that vanishes as the sample count grows
// (measured in tests/render/adaptive_test.cpp). A narrow lobe may catch none of the light
// samples; its visibility is then that of all lobes together, the best estimate of the
// shadowing there is (and as consistent: the case's probability vanishes with more samples).
// A lobe without a closed form (a fractional exponent, say) keeps the plain estimate.
// A split gets each lobe's estimate by type and, when wanted, the unshadowed light: per lobe the
// closed form where the estimate used it (the lit point's estimate times exactly 1), else the
// plain mean without visibility — so both equal the estimate bit for bit where all is visible.
template <bool kSplit>
Color combine(const LightStream& a, const LightStream& b, const Light& light, const SurfaceHit& hit, const Bsdf& bsdf,
              bool ratio, LightSplit* split) {
    const int lobes = bsdf.lobeCount();
    const bool unshadowed = kSplit && a.unoccluded;
    Color estimate[Bsdf::kMaxLobes], unoccluded[Bsdf::kMaxLobes];
    for (int l = 0; l < lobes; ++l)
        estimate[l] = (a.visible[l] * a.inverseCount() + b.visible[l] * b.inverseCount()) * 0.5f;
    if (unshadowed)
        for (int l = 0; l < lobes; ++l)
            unoccluded[l] = (a.unoccluded[l] * a.inverseCount() + b.unoccluded[l] * b.inverseCount()) * 0.5f;
    EmitterPolygon polygon;
    if (ratio && light.emittingPolygon(hit.p, polygon)) {
        const double allLobes = visibleFraction(a, b, 0, lobes);
        for (int l = 0; l < lobes; ++l) {
            double fraction = visibleFraction(a, b, l, l + 1);
            if (fraction < 0) fraction = allLobes;
            double integral;
            const Lobe& lobe = bsdf.lobe(l);
            if (fraction >= 0 && lobe.polygonIntegral(hit.p, polygon.vertices, polygon.count, integral)) {
                estimate[l] = lobe.scale() * (polygon.radiance * float(integral)) * float(fraction);
                if (unshadowed) unoccluded[l] = lobe.scale() * (polygon.radiance * float(integral));
            }
        }
    }
    Color sum;
    for (int l = 0; l < lobes; ++l) sum += estimate[l];
    if constexpr (kSplit) {
        *split = LightSplit();
        for (int l = 0; l < lobes; ++l) {
            split->byType[size_t(bsdf.lobe(l).type())] += estimate[l];
            if (unshadowed) split->unshadowed += unoccluded[l];
        }
    }
    return sum;
}

// The seed's adaptive shadow sampling, made unbiased by a cross-decision:
// the samples come in two independent streams A and B. Each first takes min/2 pilot samples.
// Whether A is extended to max/2 samples is decided by B's pilot contrast, and vice versa.
// Every sample is uniform over the light (Owen scrambling) and independent of the other
// stream, so the number of samples in A is independent of A's values; the mean of A is then
// an unbiased estimate for every possible count, hence unbiased overall, and so is the
// average of the two stream means. (Deciding A's count from A's own samples — the seed's
// rule taken literally — would correlate count and values and bias the result.)
template <bool kSplit>
Color estimateAreaLight(const Light& light, const Accel& accel, const SurfaceHit& hit, const Bsdf& bsdf,
                        const ShadowSampling& sampling, uint64_t lightKey, ShadowScratch& scratch, int& shadowRays,
                        LightSplit* split, bool unshadowed) {
    DCHECK(sampling.minSamples >= 2 && sampling.minSamples % 2 == 0 && sampling.maxSamples >= sampling.minSamples);
    const int pilot = sampling.minSamples / 2;
    const int full = sampling.maxSamples / 2;
    LightStream a(hashWords(lightKey, 0xA)), b(hashWords(lightKey, 0xB));
    Color unoccludedA[Bsdf::kMaxLobes], unoccludedB[Bsdf::kMaxLobes];
    if constexpr (kSplit)
        if (unshadowed) a.unoccluded = unoccludedA, b.unoccluded = unoccludedB;
    extend<kSplit>({{&a, pilot}, {&b, pilot}}, light, accel, hit, bsdf, sampling, scratch, shadowRays);
    if (full > pilot) {
        const bool extendA = b.contrast() > sampling.tolerance;
        const bool extendB = a.contrast() > sampling.tolerance;
        extend<kSplit>({{&a, extendA ? full : pilot}, {&b, extendB ? full : pilot}}, light, accel, hit, bsdf, sampling,
                       scratch, shadowRays);
    }
    return combine<kSplit>(a, b, light, hit, bsdf, sampling.ratioEstimator, split);
}

template <bool kSplit>
Color estimateDeltaLight(const Light& light, const Accel& accel, const SurfaceHit& hit, const Bsdf& bsdf,
                         int& shadowRays, LightSplit* split) {
    LightSample ls;
    const float none = 0;
    light.sample(hit.p, 1, &none, &none, &ls);
    const Color contribution = bsdf.f(hit.wo, ls.wi) * ls.weight * std::abs(dot(hit.ns, ls.wi));
    if constexpr (kSplit) *split = LightSplit();
    if (contribution.isBlack()) return {};
    Ray ray = hit.spawnRay(ls.wi);
    ray.d = ls.pLight - ray.o;
    ray.tMax = 1;
    ++shadowRays;
    const bool blocked = accel.occluded(ray);
    if constexpr (kSplit) {
        split->unshadowed = contribution;
        if (!blocked)
            for (int l = 0; l < bsdf.lobeCount(); ++l)
                split->byType[size_t(bsdf.lobe(l).type())] +=
                    bsdf.lobe(l).f(hit.wo, ls.wi) * ls.weight * std::abs(dot(hit.ns, ls.wi));
    }
    return blocked ? Color() : contribution;
}

}  // namespace

template <bool kSplit>
DirectLightingResult estimateDirectLighting(const RenderScene& scene, const Accel& accel, const SurfaceHit& hit,
                                            const Bsdf& bsdf, const ShadowSampling& sampling, uint64_t sampleKey,
                                            ShadowScratch& scratch, const DirectSplit* split) {
    DirectLightingResult result;
    for (size_t l = 0; l < scene.lights.size(); ++l) {
        const Light& light = *scene.lights[l];
        LightSplit* lightSplit = kSplit ? &split->perLight[l] : nullptr;
        result.radiance +=
            light.isDelta()
                ? estimateDeltaLight<kSplit>(light, accel, hit, bsdf, result.shadowRays, lightSplit)
                : estimateAreaLight<kSplit>(light, accel, hit, bsdf, sampling, hashWords(sampleKey, l), scratch,
                                            result.shadowRays, lightSplit, kSplit && split->unshadowed);
    }
    countShadingPoint(result.shadowRays);
    return result;
}

template DirectLightingResult estimateDirectLighting<false>(const RenderScene&, const Accel&, const SurfaceHit&,
                                                            const Bsdf&, const ShadowSampling&, uint64_t, ShadowScratch&,
                                                            const DirectSplit*);
template DirectLightingResult estimateDirectLighting<true>(const RenderScene&, const Accel&, const SurfaceHit&,
                                                           const Bsdf&, const ShadowSampling&, uint64_t, ShadowScratch&,
                                                           const DirectSplit*);

}  // namespace penumbra
