#include "integrator/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "core/check.h"
#include "core/fpu.h"
#include "core/parallel.h"
#include "integrator/direct_lighting.h"
#include "integrator/layers.h"
#include "integrator/pixel_sampler.h"
#include "integrator/sample_halves.h"
#include "integrator/tile_order.h"
#include "math/hash.h"
#include "math/shuffled_sobol.h"

namespace penumbra {

namespace {

struct TileContext {
    const RenderScene& scene;
    const Accel& accel;
    const PerspectiveCamera& camera;
    const RenderSettings& settings;
    StratumGrid grid;
    int sampleBegin, sampleEnd;  // the samples of each pixel this render takes (render.spp_split)
    Film& film;
    LayerLayout layers;
    ShadowSampling afterBounce;  // at hits reached through a specular bounce
    bool halves = false;         // samples alternate between two decorrelated halves (SampleHalves)
};

ShadowSampling shadowAfterBounce(const ShadowSampling& shadow) {
    ShadowSampling s = shadow;
    if (shadow.specularSamples > 0) s.minSamples = s.maxSamples = shadow.specularSamples;
    return s;
}

// The stream of camera sample `index` of the pixel (or half) keyed `key`: its first two numbers
// are the grid's jitter (CameraPattern), the third the sample's own key (PathKeys) — whichever
// pattern the render uses, so that the key does not depend on it.
SampleStream cameraStream(uint64_t key, int index) { return SampleStream(hashWords(key, uint64_t(index))); }

// The keys of a path: sample() for the numbers of this camera sample alone, `pixel` for those its
// pixel's samples share (their light samples, when stratified per pixel). A child path extends
// both by the lobe it follows. A camera sample's own key is drawn from its stream on first use
// (and kept): a camera hit without delta lobes under the shared light stratification never asks,
// and the draw (three mix64) was a tenth of renderPixel's own work.
class PathKeys {
  public:
    PathKeys(uint64_t sample, uint64_t pixel) : pixel(pixel), sample_(sample), drawn_(true) {}
    static PathKeys camera(uint64_t key, int index, uint64_t pixel) {
        PathKeys keys(0, pixel);
        keys.cameraKey_ = key;
        keys.cameraIndex_ = index;
        keys.drawn_ = false;
        return keys;
    }

    uint64_t sample() const {
        if (!drawn_) {
            SampleStream stream = cameraStream(cameraKey_, cameraIndex_);
            stream.skip(2);  // the jitter's
            sample_ = stream.nextBits();
            drawn_ = true;
        }
        return sample_;
    }
    PathKeys child(int lobe) const {
        return {hashWords(sample(), uint64_t(lobe) + 1), hashWords(pixel, uint64_t(lobe) + 1)};
    }

    uint64_t pixel;

  private:
    mutable uint64_t sample_;
    mutable bool drawn_;
    uint64_t cameraKey_ = 0;
    int cameraIndex_ = 0;
};

// Per pixel: what the AOVs record about its camera samples' first hits — how many hit, the
// nearest depth, the sums of their normals and albedos — each gathered only where its AOV is on,
// at the hit itself (not through a per-sample record the pixel reads back).
struct FirstHits {
    int count = 0;
    float depth = std::numeric_limits<float>::infinity();
    Vec3 normal;
    Color albedo;

    // A first hit; `material` null for an emitter, whose albedo is black.
    void add(const TileContext& c, const SurfaceHit& hit, const Material* material) {
        const AovSet aovs = c.film.aovs();
        ++count;
        if (hasAov(aovs, Aov::Depth)) depth = std::min(depth, c.camera.depth(hit.p));
        if (hasAov(aovs, Aov::Normal)) normal += hit.ns;
        if (material && hasAov(aovs, Aov::Albedo)) albedo += material->albedo(hit);
    }
};

struct SampleState {
    ShadowScratch& scratch;
    RayCounts& rays;
    uint32_t sampleIndex = 0;  // the camera sample's index in its pixel (or half)
    uint32_t sampleEnd = 0;    // one past the last index the pixel (or half) may take
    int shadowRays = 0;
    LayerTally* layers = nullptr;  // the compositing layers, when the film has any
    LightHistory* history = nullptr;  // per light, what the pixel's first hits found (visibility reuse), or null
};

// Which delta lobes of a hit a path follows, and the factor each one's weight gets: both (×1) while
// the path has splits left, else one, picked with probability p proportional to its weight's
// largest channel and weighted 1/p — Russian roulette between the two, unbiased, so that a
// path's work grows linearly with max_depth, not as 2^max_depth. Lobes whose weight falls below
// the throughput cutoff (or are zero) are skipped either way, and only the rest compete.
struct DeltaChoice {
    int count = 0;
    int lobe[Bsdf::kMaxDeltaLobes];
    float scale[Bsdf::kMaxDeltaLobes];
};

DeltaChoice chooseDeltaLobes(const Bsdf& bsdf, float throughput, float cutoff, int splitsLeft, uint64_t key) {
    DeltaChoice choice;
    float total = 0;
    for (int i = 0; i < bsdf.deltaCount(); ++i) {
        const float w = bsdf.delta(i).weight.maxComponent();
        if (!(w > 0) || !(throughput * w >= cutoff)) continue;
        choice.lobe[choice.count] = i;
        choice.scale[choice.count++] = 1.0f;
        total += w;
    }
    if (choice.count < 2 || splitsLeft > 0) return choice;
    // A number of its own: the children's keys extend `key` by 1 and 2, the lights' by their index.
    const float u = toUnitFloat(hashWords(key, 0x53504c4954ull)) * total;
    const float p0 = bsdf.delta(choice.lobe[0]).weight.maxComponent();
    const int pick = u < p0 ? 0 : 1;
    const float p = (pick == 0 ? p0 : total - p0) / total;
    choice.lobe[0] = choice.lobe[pick];
    choice.scale[0] = 1.0f / p;
    choice.count = 1;
    return choice;
}

// Radiance arriving at ray.o along -ray.d (Whitted: direct light at every hit, specular lobes
// followed recursively). `throughput` is the largest channel of the product of lobe weights so
// far: a path below settings.throughputCutoff contributes too little to trace. `splitsLeft`: the
// hits with two lobes where the path may still follow both (chooseDeltaLobes). Keys: the
// sample's keys, extended by the lobe index at each bounce, so every path gets its own numbers.
// kLayers: the same paths, also tallied into state.layers along `path` (integrator/layers.h);
// a render without compositing layers runs the instantiation without them (path null).
template <bool kLayers>
Color radiance(const TileContext& c, const Ray& ray, int depth, float throughput, int splitsLeft, const PathKeys& keys,
               SampleState& state, FirstHits* first, const LayerPath* path) {
    DCHECK_LE(depth, c.settings.maxDepth);
    HitRecord record;
    if (!c.accel.intersect(ray, record)) return {};
    SurfaceHit hit = c.accel.surfaceHit(ray, record);
    if (hit.light >= 0) {
        if (first) first->add(c, hit, nullptr);
        if constexpr (kLayers)
            if (first) state.layers->addFirstHit(c.camera.depth(hit.p), hit.p, -1, -1);
        const Color Le = c.scene.lights[size_t(hit.light)]->emitted(hit.wo);
        if constexpr (kLayers) state.layers->addEmission(*path, hit.light, Le);
        return Le;
    }
    const Material& material = *c.scene.materials[hit.material];
    material.applyBump(hit);
    if (first) first->add(c, hit, &material);
    if constexpr (kLayers)
        if (first)
            state.layers->addFirstHit(c.camera.depth(hit.p), hit.p, int(hit.material),
                                      c.layers.objects() ? int(c.accel.objectOf(hit.primitive)) : -1);
    Color L;
    Bsdf bsdf;
    material.bsdf(hit, bsdf);  // textures evaluated once per hit
    LayerPath here;
    if constexpr (kLayers) {
        here = *path;
        if (!hit.frontFace) here.weight = here.weight * material.interiorTransmittance(hit.t * length(ray.d));
    }
    if (bsdf.lobeCount() > 0) {
        DirectSplit split;
        if constexpr (kLayers) split = state.layers->split(here);
        const ShadowSampling& shadow = depth > 0 ? c.afterBounce : c.settings.shadow;
        const uint32_t perStream = uint32_t(shadow.maxSamples / 2);
        const LightSampleKeys lightKeys =
            shadow.sharesPixelStratification()
                ? LightSampleKeys{keys.pixel, state.sampleIndex * perStream, state.sampleEnd * perStream}
                : LightSampleKeys{keys.sample(), 0, perStream};
        const DirectLightingResult direct = estimateDirectLighting<kLayers>(
            c.scene, c.accel, hit, bsdf, shadow, lightKeys, state.scratch, kLayers ? &split : nullptr,
            depth == 0 ? state.history : nullptr);
        if constexpr (kLayers) state.layers->addDirect(here);
        L += direct.radiance;
        state.shadowRays += direct.shadowRays;
    }
    if (depth < c.settings.maxDepth && bsdf.deltaCount() > 0) {  // most hits have none: no choice to make
        const DeltaChoice follow =
            chooseDeltaLobes(bsdf, throughput, c.settings.throughputCutoff, splitsLeft, keys.sample());
        const int childSplits = follow.count > 1 ? splitsLeft - 1 : splitsLeft;
        for (int k = 0; k < follow.count; ++k) {
            const int i = follow.lobe[k];
            const DeltaLobe& lobe = bsdf.delta(i);
            const Color weight = follow.scale[k] == 1.0f ? lobe.weight : lobe.weight * follow.scale[k];
            const Ray bounce = hit.spawnRay(lobe.wi);
            ++(lobe.transmission ? state.rays.refraction : state.rays.reflection);
            LayerPath onward;
            if constexpr (kLayers)
                onward = {here.weight * weight, depth + 1,
                          depth > 0 ? here.firstBounce : lobe.transmission ? PathClass::Transmission : PathClass::Reflection};
            L += weight * radiance<kLayers>(c, bounce, depth + 1, throughput * lobe.weight.maxComponent(), childSplits,
                                            keys.child(i), state, nullptr, kLayers ? &onward : nullptr);
        }
    }
    // Hit from inside: the segment just travelled lay in this material (nested media are not
    // modelled), so its absorption applies to everything seen along it.
    if (!hit.frontFace) L = L * material.interiorTransmittance(hit.t * length(ray.d));
    return L;
}

// A pixel's camera-sample pattern: jittered strata of the grid (a new stratification every
// grid.count() samples), or Owen-scrambled Sobol' points keyed by the pixel (or by a half of its
// samples), their index shuffled: the pixel's light points s·M/2 … (the per-pixel
// stratification) use related indices, and unshuffled the camera point's stratum would follow
// the light points' — from 16 spp on that correlation left 2–3× the jittered grid's relMSE.
// Both are pure functions of (key, s, seed); the Sobol' scramble and shuffle seeds are mixed once
// per pixel here rather than once per sample, and the Sobol' points are made a chunk of samples at
// a time (ShuffledSobol2D), kept until the pixel's samples move past it; a chunk ends at the
// pixel's last sample, and one of fewer than kMinChunk samples (a render of 1 or 2 spp) is made a
// point at a time.
class CameraPattern {
  public:
    // indexEnd: one past the last sample index the pixel (or half) may take.
    CameraPattern(const TileContext& c, uint64_t key, int indexEnd)
        : grid_(c.grid), sobol_(c.settings.cameraSampling == CameraSampling::Sobol),
          points_(sobol_ ? key : 0, sobol_ ? uint32_t(hashWords(key, 0x43414d4552ull)) : 0), indexEnd_(indexEnd) {}

    // Offset of sample s inside the pixel keyed `key`; the grid's jitter is the first two numbers
    // of the sample's stream (cameraStream).
    void offset(uint64_t key, int s, float& ox, float& oy) {
        if (sobol_) {
            const int lane = s % ShuffledSobol2D::kChunk, first = s - lane;
            const int count = std::min(ShuffledSobol2D::kChunk, indexEnd_ - first);
            if (count < ShuffledSobol2D::kMinChunk) {
                points_.point(uint32_t(s), ox, oy);
                return;
            }
            if (first != chunk_) {
                chunk_ = first;
                points_.points(uint32_t(first), count, u_, v_);
            }
            ox = u_[lane];
            oy = v_[lane];
            return;
        }
        SampleStream stream = cameraStream(key, s);
        const float jx = stream.next(), jy = stream.next();
        grid_.position(s % grid_.count(), jx, jy, ox, oy);
    }

  private:
    const StratumGrid& grid_;
    bool sobol_;
    ShuffledSobol2D points_;
    int indexEnd_;
    int chunk_ = -1;  // the first sample of the chunk in u_, v_ (none yet)
    float u_[ShuffledSobol2D::kChunk], v_[ShuffledSobol2D::kChunk];
};

// Adds a camera sample's radiance to the pixel's sum, unless the sample, its luminance or the
// sum with it is not finite (a light of 3e38 times a BSDF overflows; 0 × inf is NaN): then the
// sum stays as it was, the sample counts as black, and the caller counts it. So no NaN or
// infinity reaches the film, and --stats says how many samples were lost (samples.non_finite).
bool accumulate(Color& sum, const Color& L) {
    const Color next = sum + L;
    if (!next.isFinite() || !std::isfinite(L.luminance())) return false;
    sum = next;
    return true;
}

// halfSums: with c.halves, each half's radiance sum of the samples taken here (2 colours).
template <bool kLayers>
FilmPixel renderPixel(const TileContext& c, int x, int y, ShadowScratch& scratch, RayCounts& rays, LayerTally* layers,
                      Color* halfSums = nullptr) {
    const AdaptiveSampling& adaptive = c.settings.adaptive;
    const int round = c.grid.count();
    // Sample indices [begin, end): a part of the grid's samples (without adaptivity: then
    // begin = 0), or rounds of the grid up to max_spp.
    const int begin = c.sampleBegin, end = adaptive.enabled ? std::max(round, adaptive.maxSpp) : c.sampleEnd;
    const uint64_t pixelKey = hashWords(c.settings.seed, uint64_t(uint32_t(x)) << 32 | uint32_t(y));
    // With halves, sample s is sample s / 2 of half s % 2, each half keyed on its own (half 0 by
    // the pixel's key), so that the halves' numbers are independent and every prefix of a half
    // is stratified as a render of that many samples is.
    const uint64_t halfKeys[2] = {pixelKey, c.halves ? hashWords(pixelKey, 0x48414c46ull) : 0};
    // Half h takes the indices s / 2 of the samples s < end with s % 2 = h.
    const int indexEnd[2] = {c.halves ? (end + 1) / 2 : end, end / 2};
    CameraPattern firstPattern(c, halfKeys[0], indexEnd[0]);
    std::optional<CameraPattern> secondPattern =
        c.halves ? std::optional<CameraPattern>(std::in_place, c, halfKeys[1], indexEnd[1]) : std::nullopt;
    FilmPixel px;
    FirstHits first;
    int s = begin;
    double sumY = 0, sumY2 = 0;  // luminance moments, for the error estimate and adaptivity
    SampleState state{scratch, rays, 0, 0, 0, layers};
    if (c.settings.shadow.reuseProbability < 1) {
        scratch.history.assign(c.scene.lights.size(), LightHistory());
        state.history = scratch.history.data();
    }
    // The pixel's light samples, when its camera samples share them (render.shadow_samples.stratification).
    const uint64_t pixelLightKeys[2] = {hashWords(halfKeys[0], 0x4c49474854ull),
                                        c.halves ? hashWords(halfKeys[1], 0x4c49474854ull) : 0};
    if constexpr (kLayers) layers->clear();
    for (int target = std::min(begin + round, end);; target = std::min(target + round, end)) {
        for (; s < target; ++s) {
            const int half = c.halves ? s & 1 : 0, index = c.halves ? s >> 1 : s;
            const uint64_t key = halfKeys[half];
            state.sampleIndex = uint32_t(index);
            state.sampleEnd = uint32_t(indexEnd[half]);
            float ox, oy;
            (half ? *secondPattern : firstPattern).offset(key, index, ox, oy);
            const Ray ray = c.camera.generateRay(float(x) + ox, float(y) + oy);
            ++rays.camera;
            const LayerPath camera;
            Color L = radiance<kLayers>(c, ray, 0, 1.0f, c.settings.specularSplits, PathKeys::camera(key, index, pixelLightKeys[half]),
                                        state, &first, kLayers ? &camera : nullptr);
            const bool finite = accumulate(px.rgb, L);
            if constexpr (kLayers) layers->endSample(finite);  // a dropped sample is dropped from the layers too
            if (!finite) {
                L = Color();
                ++rays.nonFiniteSamples;
            }
            if (halfSums) halfSums[half] += L;
            sumY += L.luminance();
            sumY2 += double(L.luminance()) * L.luminance();
        }
        if (s >= end) break;
        const int spp = s;    // adaptive, so begin = 0
        if (spp < 2) continue;  // no variance from one sample
        const double mean = sumY / spp, variance = std::max(0.0, sumY2 / spp - mean * mean) * spp / (spp - 1);
        if (std::sqrt(variance / spp) <= std::max(double(adaptive.targetError) * mean, 1e-3)) break;
    }
    const int spp = s - begin;
    rays.shadow += uint64_t(state.shadowRays);
    const float invSpp = 1.0f / float(spp);
    px.rgb *= invSpp;
    px.depth = first.depth;
    px.albedo = first.albedo * invSpp;
    px.alpha = float(first.count) * invSpp;
    px.samples = float(state.shadowRays) * invSpp;
    px.spp = float(spp);
    // The i.i.d. standard error; stratified samples have less, so it errs on the safe side.
    const double mean = sumY / spp;
    px.error = spp > 1 ? float(std::sqrt(std::max(0.0, sumY2 / spp - mean * mean) / (spp - 1))) : 0.0f;
    // A part of an spp split keeps its hits' mean normal unnormalised, so that penumbra merge can
    // weight the parts by their hits and normalise the sum, as the whole render does.
    px.normal = first.normal;
    if (first.count > 0 && c.settings.splitParts > 1)
        px.normal *= 1.0f / float(first.count);
    else if (first.count > 0 && lengthSquared(px.normal) > 0)
        px.normal = normalize(px.normal);
    return px;
}

}  // namespace

namespace {

// The cheap pre-pass of tile_order "cost": one camera sample at every fourth pixel of each row
// and column of a tile (1/16 of its pixels at 1 spp), timed. Returns seconds per tile.
std::vector<double> estimateTileCosts(const TileContext& full, const TileGrid& grid, const ParallelOptions& parallel) {
    RenderSettings quick = full.settings;
    quick.spp = 1;
    quick.adaptive.enabled = false;
    const TileContext c{full.scene, full.accel, full.camera, quick,      StratumGrid::forSpp(1), 0, 1,
                        full.film,  full.layers, full.afterBounce, false};
    std::vector<double> cost(grid.count());
    parallelForWorkers(
        grid.count(),
        [&](size_t t, int) {
            const ScopedFlushDenormals ftz;
            const PixelBounds b = grid.bounds(t);
            RayCounts rays;
            ShadowScratch scratch;
            const auto start = std::chrono::steady_clock::now();
            for (int y = b.y0; y < b.y1; y += 4)
                for (int x = b.x0; x < b.x1; x += 4) renderPixel<false>(c, x, y, scratch, rays, nullptr);
            cost[t] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        },
        parallel);
    return cost;
}

}  // namespace

TileGrid tileGridOf(const Film& film, const RenderSettings& settings) { return TileGrid(film.dataWindow(), settings.tileSize); }

RenderStats renderImage(const RenderScene& scene, const Accel& accel, const PerspectiveCamera& camera,
                        const RenderSettings& settings, Film& film, const RenderOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const TileGrid grid = tileGridOf(film, settings);
    const StratumGrid strata = StratumGrid::forSpp(settings.spp);
    // Part k of K: samples ⌊k·n/K⌋ … ⌊(k+1)·n/K⌋ − 1 of the grid's n.
    const long long n = strata.count(), k = settings.splitPart, parts = std::max(1, settings.splitParts);
    SampleHalves* halves = options.halves;
    const TileContext context{scene,
                              accel,
                              camera,
                              settings,
                              strata,
                              halves ? halves->begin : int(n * k / parts),
                              halves ? halves->end : int(n * (k + 1) / parts),
                              film,
                              LayerLayout(film, scene),
                              shadowAfterBounce(settings.shadow),
                              halves != nullptr};
    if (context.layers.any()) CHECK_EQ(scene.lightGroup.size(), scene.lights.size());
    // The compositing layers hold per-sample averages that a round could not add to (refused by the caller).
    if (halves) {
        CHECK(!context.layers.any() && !settings.adaptive.enabled);
        CHECK_EQ(halves->sums.size(), 2 * size_t(grid.window.width()) * size_t(grid.window.height()));
    }

    ScheduleOptions schedule;
    schedule.parallel = {settings.partitioner, options.pinThreads};
    schedule.observer = options.observer;
    const TileScheduler scheduler(grid, schedule);
    const std::vector<uint32_t> order =
        orderTiles(grid, settings.tileOrder,
                   settings.tileOrder == TileOrder::CostFirst ? estimateTileCosts(context, grid, schedule.parallel)
                                                              : std::vector<double>());

    const bool timePixels = hasAov(film.aovs(), Aov::Cost);
    RenderStats stats;
    stats.log = options.resume ? *options.resume : TileLog(grid.count());
    CHECK_EQ(stats.log.tiles.size(), grid.count());
    scheduler.run(
        order,
        [&](size_t t, RayCounts& rays) {
            const ScopedFlushDenormals ftz;
            const PixelBounds b = grid.bounds(t);
            ShadowScratch scratch;
            std::optional<LayerTally> layers;
            if (context.layers.any()) layers.emplace(context.layers, scene.lightGroup);
            for (int y = b.y0; y < b.y1; ++y) {
                if (scheduler.abandoning()) return false;
                for (int x = b.x0; x < b.x1; ++x) {
                    if (halves) {
                        const size_t i =
                            size_t(y - grid.window.y0) * size_t(grid.window.width()) + size_t(x - grid.window.x0);
                        const auto pixelStart = std::chrono::steady_clock::now();
                        FilmPixel px = renderPixel<false>(context, x, y, scratch, rays, nullptr, &halves->sums[2 * i]);
                        if (timePixels)
                            px.cost = std::chrono::duration<float>(std::chrono::steady_clock::now() - pixelStart).count();
                        if (halves->begin > 0)
                            px = continuePixel(film.pixel(x, y), halves->begin, px, &halves->sums[2 * i]);
                        film.set(x, y, px);
                        continue;
                    }
                    if (!timePixels && !layers) {
                        film.set(x, y, renderPixel<false>(context, x, y, scratch, rays, nullptr));
                        continue;
                    }
                    const auto pixelStart = std::chrono::steady_clock::now();
                    FilmPixel px = layers ? renderPixel<true>(context, x, y, scratch, rays, &*layers)
                                          : renderPixel<false>(context, x, y, scratch, rays, nullptr);
                    if (timePixels)
                        px.cost = std::chrono::duration<float>(std::chrono::steady_clock::now() - pixelStart).count();
                    film.set(x, y, px);
                    if (layers) film.setLayers(x, y, layers->average(int(px.spp)).data());
                }
            }
            return true;
        },
        stats.log);

    for (const WorkerTotals& w : stats.log.workers) stats.rays += w.rays;
    stats.samplesPerPixel = context.grid.count();
    stats.sampleBegin = context.sampleBegin;
    stats.sampleEnd = context.sampleEnd;
    stats.meanSamplesPerPixel = double(stats.log.doneRays().camera) /
                                double(std::max<size_t>(1, size_t(grid.window.width()) * size_t(grid.window.height())));
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    accel.checkErrors("rendering");
    return stats;
}

}  // namespace penumbra
