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
    LightStream(LightPoints& points, int id, const LightSampleKeys& keys)
        : points(points), id(id), firstIndex(keys.firstIndex), indexEnd(keys.indexEnd) {}

    LightPoints& points;  // this stream's and its twin's
    int id;               // 0 for stream A, 1 for B (LightPoints::copy)
    uint32_t firstIndex;  // the sequence's number of this stream's sample 0 (LightSampleKeys)
    uint32_t indexEnd;
    int count = 0;
    Color visible[Bsdf::kMaxLobes];
    Color* unoccluded = nullptr;  // per lobe, every sample's contribution, blocked or not: for a split or reuse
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

// Stream A's sequence is keyed by the light key extended by 0xA, B's by 0xB.
void LightPoints::rekey(uint64_t key, size_t lightIndex) {
    streamKey = key;
    light = lightIndex;
    valid = true;
    lightKey = hashWords(key, lightIndex);
    a = ScrambledSobol2D(hashWords(lightKey, 0xA));
    b = ScrambledSobol2D(hashWords(lightKey, 0xB));
    count = 0;
}

void LightPoints::make(uint32_t number, int n, uint32_t indexEnd) {
    DCHECK(n > 0 && n <= kChunk);
    constexpr int kBlock = ScrambledSobol2D::kBlock;
    static_assert(kChunk % kBlock == 0);
    const uint32_t ahead = indexEnd - number;
    const int wanted = std::max(n, int(std::min(uint32_t(count == 0 ? kBlock : kChunk), ahead)));
    count = wanted <= ScrambledSobol2D::kHalfBlock ? ScrambledSobol2D::kHalfBlock
                                                   : (wanted + kBlock - 1) / kBlock * kBlock;
    first = number;
    ScrambledSobol2D::points(a, b, first, count, u, v);
}

namespace {

// Samples wanted for one stream: [stream.count, end).
struct SampleRange {
    LightStream* stream;
    int end;
};

float channelSum(const Color& c) { return c.r + c.g + c.b; }

// What the flush of a batch adds to its streams besides the visible sums (extend), where a
// setting or a stream asks for it: the unoccluded sums of a stream that has them, the lobe
// weights (the ratio estimator), the range of the light seen (the adaptive rule). Apart from the
// visible sums' loop, so that the default path (none of them) carries neither their loops nor
// their tests.
[[gnu::noinline]] void addStatistics(ShadowScratch& scratch, int lobes, const uint8_t* hidden, bool keepWeights,
                                     bool keepContrast) {
    for (int k = 0, begin = 0; k < scratch.runs; begin += scratch.runLength[k++]) {
        LightStream& stream = *scratch.runStream[k];
        const int end = begin + scratch.runLength[k];
        for (int l = 0; l < lobes; ++l) {
            const ColorBatch& c = scratch.contribution[l];
            // A sample without a ray contributes black to every lobe.
            if (stream.unoccluded) {
                Color all = stream.unoccluded[l];
                for (int i = begin; i < end; ++i) all += c[i];
                stream.unoccluded[l] = all;
            }
            if (keepWeights)
                for (int i = begin; i < end; ++i) stream.weight[l].add(channelSum(c[i]), !hidden[i]);
        }
        if (keepContrast)
            for (int i = begin; i < end; ++i) {
                const Color seen = hidden[i] ? Color() : scratch.samples.Le[i];
                stream.seenMin = min(stream.seenMin, seen);
                stream.seenMax = max(stream.seenMax, seen);
            }
    }
}

// Shadow ray i from the origin on wi[i]'s side of ng to pLight[i] (t = 1 at the light; emitters
// never block shadow rays), for lanes [0, count). The batches are distinct (__restrict), so the
// loop runs as vector instructions.
void aimShadowRays(int count, const Vec3Batch& __restrict wi, const Vec3Batch& __restrict pLight, const Vec3 ng,
                   const Vec3 above, const Vec3 below, Vec3Batch& __restrict o, Vec3Batch& __restrict d) {
    for (int i = 0; i < count; ++i) {
        const bool isBelow = wi.x[i] * ng.x + wi.y[i] * ng.y + wi.z[i] * ng.z < 0;
        o.x[i] = isBelow ? below.x : above.x;
        o.y[i] = isBelow ? below.y : above.y;
        o.z[i] = isBelow ? below.z : above.z;
        d.x[i] = pLight.x[i] - o.x[i];
        d.y[i] = pLight.y[i] - o.y[i];
        d.z[i] = pLight.z[i] - o.z[i];
    }
}

// Adds the samples of both ranges (streams A and B of estimateAreaLight; a fixed pair, so the
// queueing loop below is unrolled for it): light samples for a whole batch at once (both streams'
// Sobol' points from their LightPoints, then the light's samples), then their shadow rays together, so one Embree
// packet call serves both streams of a light. The contrast is kept only for the adaptive rule and
// the lobe weights only for the ratio estimator: per shadow ray, a setting that is off costs
// nothing; so do the unoccluded sums, kept only by a stream that has them (a split's unshadowed
// light, visibility reuse; keepUnoccluded says whether the ranges' streams have them: all or
// none do). Without `trace` no ray is traced and every sample counts as blocked:
// only the unoccluded sums are kept (reuse's unshadowed estimate).
// Compiled for AVX2 too (the flush inlined into it, so its loops over the batch's lanes are part
// of each version), picked for the CPU when the program is loaded: the default batch of 8 samples
// is one vector step per loop. No "fma" among the targets, so both versions give the same bits.
PENUMBRA_TARGET_CLONES("avx2", "default") void extend(const SampleRange (&ranges)[2], const Light& light,
                                                      const Accel& accel, const SurfaceHit& hit, const Bsdf& bsdf,
                                                      const ShadowSampling& sampling, ShadowScratch& scratch,
                                                      int& shadowRays, bool keepUnoccluded, bool trace = true) {
    const bool keepContrast = sampling.minSamples < sampling.maxSamples;
    const bool keepWeights = sampling.ratioEstimator;
    const bool keepStatistics = keepContrast || keepWeights || keepUnoccluded;
    const int lobes = bsdf.lobeCount();
    int pending = 0;
    const Vec3 ns = hit.ns, ng = hit.ng;
    LightSamples& ls = scratch.samples;
    ShadowRays& rays = scratch.rays;
    rays.leaving = hit.primitive;
    // The loops over a batch's lanes keep each lane's arithmetic as the scalar code had it
    // (math/batch.h), so they run as vector instructions and give the same bits.
    auto flush = [&]() __attribute__((always_inline)) {
        const int n = pending;  // a copy: stores to int arrays could otherwise change it, to the compiler
        light.sample(hit.p, n, scratch.u, scratch.v, ls);
        std::fill_n(scratch.contributes, n, 0);
        for (int l = 0; l < lobes; ++l) {
            ColorBatch& c = scratch.contribution[l];
            bsdf.lobe(l).weightedF(hit.wo, ns, n, ls.wi, ls.weight, c);
            // | rather than ||: no branch per lane, so the loop vectorises.
            for (int i = 0; i < n; ++i)
                scratch.contributes[i] |= int32_t((c.r[i] != 0) | (c.g[i] != 0) | (c.b[i] != 0));
        }
        // Every lane's ray in place; a sample that does not contribute (behind the surface or
        // the light) needs none, and then the rays of those that do are moved down over it, in
        // order — rarely: most shading points see the light's front.
        aimShadowRays(n, ls.wi, ls.pLight, ng, scratch.origins.above, scratch.origins.below, rays.o, rays.d);
        int traced = 0;
        for (int i = 0; i < n; ++i) traced += scratch.contributes[i];
        if (traced < n)
            for (int i = 0, k = 0; i < n; ++i)
                if (scratch.contributes[i]) {
                    rays.o.set(k, rays.o[i]);
                    rays.d.set(k, rays.d[i]);
                    ++k;
                }
        rays.count = traced;
        // hidden[i]: 1 when sample i has no ray or its ray is blocked.
        const uint8_t* hidden = scratch.blocked;
        if (!trace || traced == 0) {
            std::fill_n(scratch.hidden, n, uint8_t(1));
            hidden = scratch.hidden;
        } else {
            accel.occluded(rays, scratch.blocked);
            shadowRays += traced;
            if (traced < n) {
                for (int i = 0, k = 0; i < n; ++i) scratch.hidden[i] = scratch.contributes[i] ? scratch.blocked[k++] : 1;
                hidden = scratch.hidden;
            }
        }
        // Each stream's visible sums, lobe by lobe, in sample order (each lobe's sum takes its
        // terms in the order it always did). A sample adds black where it does not count, which
        // changes no bit: a sum that starts at +0 is never −0 (rounding to nearest, only −0 + −0
        // is), and x + 0 = x for every other x. So the loop needs no branch per sample.
        for (int k = 0, begin = 0; k < scratch.runs; begin += scratch.runLength[k++]) {
            LightStream& stream = *scratch.runStream[k];
            const int end = begin + scratch.runLength[k];
            stream.count += scratch.runLength[k];
            for (int l = 0; l < lobes; ++l) {
                const ColorBatch& c = scratch.contribution[l];
                Color visible = stream.visible[l];
                for (int i = begin; i < end; ++i) visible += hidden[i] ? Color() : c[i];
                stream.visible[l] = visible;
            }
        }
        if (keepStatistics) addStatistics(scratch, lobes, hidden, keepWeights, keepContrast);
        pending = 0;
        scratch.runs = 0;
    };
    scratch.runs = 0;
    LightStream &a = *ranges[0].stream, &b = *ranges[1].stream;
    if (const int n = ranges[0].end - a.count;
        n > 0 && b.count == a.count && ranges[1].end == ranges[0].end && 2 * n <= ShadowScratch::kBatch) {
        // Most calls: both streams take the same numbers, in one batch (one look-up for both).
        a.points.copyBoth(a.firstIndex + uint32_t(a.count), n, a.indexEnd, scratch.u, scratch.v);
        scratch.runStream[0] = &a;
        scratch.runStream[1] = &b;
        scratch.runLength[0] = scratch.runLength[1] = n;
        scratch.runs = 2;
        pending = 2 * n;
        flush();
        return;
    }
    for (const SampleRange& range : ranges) {
        LightStream& stream = *range.stream;
        for (int index = stream.count; index < range.end;) {
            const int n = std::min(range.end - index, ShadowScratch::kBatch - pending);
            stream.points.copy(stream.id, stream.firstIndex + uint32_t(index), n, stream.indexEnd, scratch.u + pending,
                               scratch.v + pending);
            scratch.runStream[scratch.runs] = &stream;
            scratch.runLength[scratch.runs++] = n;
            pending += n;
            index += n;
            if (pending == ShadowScratch::kBatch) flush();
        }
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

// How visibility reuse (LightHistory) treats this estimate: `traced` or not, against a baseline
// of the unshadowed estimate (`visibleBaseline`) or of 0, with rays traced with probability
// 1/invProbability.
struct Reuse {
    bool traced;
    bool visibleBaseline;
    float invProbability;
};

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
// With reuse, per lobe: B + (E − B)·invProbability where traced, else B, for E the estimate above
// and B the baseline (the plain unshadowed mean of the same streams, or 0). The coin that decided
// `traced` is independent of the samples, so its expectation is E's: the shadowed part E − B is
// Russian-rouletted, and B is a control variate whose own expectation is exact either way.
// A split gets each lobe's estimate by type and, when wanted, the unshadowed light: per lobe the
// closed form where the estimate used it (the lit point's estimate times exactly 1), else the
// plain mean without visibility — so both equal the estimate bit for bit where all is visible.
template <bool kSplit>
Color combine(const LightStream& a, const LightStream& b, const Light& light, const SurfaceHit& hit, const Bsdf& bsdf,
              bool ratio, const Reuse* reuse, bool unshadowed, LightSplit* split) {
    const int lobes = bsdf.lobeCount();
    Color estimate[Bsdf::kMaxLobes], unoccluded[Bsdf::kMaxLobes];
    for (int l = 0; l < lobes; ++l)
        estimate[l] = (a.visible[l] * a.inverseCount() + b.visible[l] * b.inverseCount()) * 0.5f;
    if (a.unoccluded)
        for (int l = 0; l < lobes; ++l)
            unoccluded[l] = (a.unoccluded[l] * a.inverseCount() + b.unoccluded[l] * b.inverseCount()) * 0.5f;
    Color baseline[Bsdf::kMaxLobes];
    if (reuse && reuse->visibleBaseline) std::copy_n(unoccluded, lobes, baseline);
    // Only the ratio estimator needs the polygon (eight vertices to clear per shading point).
    if (ratio) {
        EmitterPolygon polygon;
        if (light.emittingPolygon(hit.p, polygon)) {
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
    }
    if (reuse)
        for (int l = 0; l < lobes; ++l)
            estimate[l] =
                reuse->traced ? baseline[l] + (estimate[l] - baseline[l]) * reuse->invProbability : baseline[l];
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

// What a traced estimate's two streams found, for the pixel's LightHistory: a stream's visible
// sums equal its unoccluded ones bit for bit exactly when no contributing sample was blocked
// (the same terms added in the same order), and are black when every one was.
void remember(const LightStream& a, const LightStream& b, int lobes, LightHistory& history) {
    bool any = false, allVisible = true, allHidden = true;
    for (const LightStream* s : {&a, &b})
        for (int l = 0; l < lobes; ++l) {
            const bool contributes = !s->unoccluded[l].isBlack();
            any = any || contributes;
            allVisible = allVisible && s->visible[l] == s->unoccluded[l];
            allHidden = allHidden && s->visible[l].isBlack();
        }
    if (!any || history.agreeing < 0) return;  // the light is behind the point: nothing learned
    if (!allVisible && !allHidden) {
        history.agreeing = -1;
        return;
    }
    if (history.agreeing > 0 && history.visible != allVisible) history.agreeing = 0;
    history.visible = allVisible;
    ++history.agreeing;
}

// The light's key and points from the scratch's memo, rekeyed where it does not hold them
// (inline: the look-up is most calls' whole work).
inline LightPoints& pointsOf(uint64_t streamKey, size_t light, ShadowScratch& scratch) {
    LightPoints& p = scratch.points[(streamKey + light) % ShadowScratch::kPointSlots];
    if (!p.valid || p.streamKey != streamKey || p.light != light) [[unlikely]]
        p.rekey(streamKey, light);
    return p;
}

// The seed's adaptive shadow sampling, made unbiased by a cross-decision:
// the samples come in two independent streams A and B. Each first takes min/2 pilot samples.
// Whether A is extended to max/2 samples is decided by B's pilot contrast, and vice versa.
// Every sample is uniform over the light (Owen scrambling) and independent of the other
// stream, so the number of samples in A is independent of A's values; the mean of A is then
// an unbiased estimate for every possible count, hence unbiased overall, and so is the
// average of the two stream means. (Deciding A's count from A's own samples — the seed's
// rule taken literally — would correlate count and values and bias the result.)
// With a history (visibility reuse) that has seen enough agreeing samples at this primitive, a
// coin of the sample's own picks whether to trace at all (combine says why that is unbiased);
// one that does not trace takes the pilot samples without rays for the unshadowed baseline, or
// nothing at all against a hidden baseline (unless a split wants the unshadowed light).
template <bool kSplit>
Color estimateAreaLight(const Light& light, const Accel& accel, const SurfaceHit& hit, const Bsdf& bsdf,
                        const ShadowSampling& sampling, LightPoints& points, const LightSampleKeys& keys,
                        ShadowScratch& scratch, int& shadowRays, LightSplit* split, bool unshadowed,
                        LightHistory* history) {
    DCHECK(sampling.minSamples >= 2 && sampling.minSamples % 2 == 0 && sampling.maxSamples >= sampling.minSamples);
    const int pilot = sampling.minSamples / 2;
    const int full = sampling.maxSamples / 2;
    Reuse reuse{true, false, 1.0f};
    bool reused = false;
    if (history) {
        if (history->primitive.geomID != hit.primitive.geomID || history->primitive.primID != hit.primitive.primID ||
            history->primitive.instID != hit.primitive.instID)
            *history = {hit.primitive, 0, false};
        reused = history->agreeing >= sampling.reuseAfter;
        if (reused) {
            // A number of its own: the streams are scrambled by the light key extended by 0xA and 0xB.
            reuse = {toUnitFloat(hashWords(points.lightKey, 0xC014, keys.firstIndex)) < sampling.reuseProbability,
                     history->visible, 1.0f / sampling.reuseProbability};
            if (!reuse.traced && !reuse.visibleBaseline && !unshadowed) {
                if constexpr (kSplit) *split = LightSplit();
                return {};
            }
        }
    }
    LightStream a(points, 0, keys), b(points, 1, keys);
    // The unoccluded sums in the scratch, cleared only where kept (not per shading point).
    const bool keepUnoccluded = (kSplit && unshadowed) || history;
    if (keepUnoccluded) {
        a.unoccluded = scratch.unoccluded[0];
        b.unoccluded = scratch.unoccluded[1];
        std::fill_n(a.unoccluded, bsdf.lobeCount(), Color());
        std::fill_n(b.unoccluded, bsdf.lobeCount(), Color());
    }
    extend({{&a, pilot}, {&b, pilot}}, light, accel, hit, bsdf, sampling, scratch, shadowRays, keepUnoccluded,
           reuse.traced);
    if (reuse.traced && full > pilot) {
        const bool extendA = b.contrast() > sampling.tolerance;
        const bool extendB = a.contrast() > sampling.tolerance;
        extend({{&a, extendA ? full : pilot}, {&b, extendB ? full : pilot}}, light, accel, hit, bsdf, sampling, scratch,
               shadowRays, keepUnoccluded);
    }
    if (history && reuse.traced) remember(a, b, bsdf.lobeCount(), *history);
    return combine<kSplit>(a, b, light, hit, bsdf, sampling.ratioEstimator, reused ? &reuse : nullptr,
                           kSplit && unshadowed, split);
}

template <bool kSplit>
Color estimateDeltaLight(const Light& light, const Accel& accel, const SurfaceHit& hit, const Bsdf& bsdf,
                         const OffsetOrigins& origins, int& shadowRays, LightSplit* split) {
    const LightSample ls = light.sampleDelta(hit.p);
    const Color contribution = bsdf.f(hit.wo, ls.wi) * ls.weight * std::abs(dot(hit.ns, ls.wi));
    if constexpr (kSplit) *split = LightSplit();
    if (contribution.isBlack()) return {};
    Ray ray;
    ray.o = origins.toward(ls.wi, hit.ng);  // hit.spawnRay(ls.wi)'s
    ray.d = ls.pLight - ray.o;
    ray.tMax = 1;
    ray.leaving = hit.primitive;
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
                                            const Bsdf& bsdf, const ShadowSampling& sampling,
                                            const LightSampleKeys& keys, ShadowScratch& scratch,
                                            const DirectSplit* split, LightHistory* history) {
    DirectLightingResult result;
    // offsetRayOrigin depends on w only through the side of ng it points to: two origins serve
    // every shadow ray of this point, toward every light.
    scratch.origins = hit.spawnOrigins();
    for (size_t l = 0; l < scene.lights.size(); ++l) {
        const Light& light = *scene.lights[l];
        LightSplit* lightSplit = kSplit ? &split->perLight[l] : nullptr;
        result.radiance +=
            light.isDelta()
                ? estimateDeltaLight<kSplit>(light, accel, hit, bsdf, scratch.origins, result.shadowRays, lightSplit)
                : estimateAreaLight<kSplit>(light, accel, hit, bsdf, sampling, pointsOf(keys.stream, l, scratch), keys,
                                            scratch, result.shadowRays, lightSplit,
                                            kSplit && split->unshadowed, history ? &history[l] : nullptr);
    }
    countShadingPoint(result.shadowRays);
    return result;
}

template DirectLightingResult estimateDirectLighting<false>(const RenderScene&, const Accel&, const SurfaceHit&,
                                                            const Bsdf&, const ShadowSampling&, const LightSampleKeys&,
                                                            ShadowScratch&, const DirectSplit*, LightHistory*);
template DirectLightingResult estimateDirectLighting<true>(const RenderScene&, const Accel&, const SurfaceHit&,
                                                           const Bsdf&, const ShadowSampling&, const LightSampleKeys&,
                                                           ShadowScratch&, const DirectSplit*, LightHistory*);

}  // namespace penumbra
