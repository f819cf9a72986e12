#include "integrator/renderer.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <vector>

#include "core/check.h"
#include "core/fpu.h"
#include "core/parallel.h"
#include "integrator/direct_lighting.h"
#include "integrator/pixel_sampler.h"
#include "math/hash.h"
#include "math/sobol2d.h"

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
};

// Per camera sample: what the AOVs record about the first hit.
struct FirstHit {
    bool hit = false;
    float depth = 0;
    Vec3 normal;
    Color albedo;
};

struct SampleState {
    ShadowScratch& scratch;
    RayCounts& rays;
    int shadowRays = 0;
};

// Radiance arriving at ray.o along -ray.d (Whitted: direct light at every hit, specular lobes
// followed recursively). `throughput` is the largest channel of the product of lobe weights so
// far: a path below settings.throughputCutoff contributes too little to trace. Keys: the
// sample's key, extended by the lobe index at each bounce, so every path gets its own numbers.
Color radiance(const TileContext& c, const Ray& ray, int depth, float throughput, uint64_t key, SampleState& state,
               FirstHit* first) {
    DCHECK_LE(depth, c.settings.maxDepth);
    HitRecord record;
    if (!c.accel.intersect(ray, record)) return {};
    SurfaceHit hit = c.accel.surfaceHit(ray, record);
    if (hit.light >= 0) {
        if (first) *first = {true, c.camera.depth(hit.p), hit.ns, Color()};
        return c.scene.lights[size_t(hit.light)]->emitted(hit.wo);
    }
    const Material& material = *c.scene.materials[hit.material];
    material.applyBump(hit);
    if (first)
        *first = {true, c.camera.depth(hit.p), hit.ns,
                  hasAov(c.film.aovs(), Aov::Albedo) ? material.albedo(hit) : Color()};
    Color L;
    Bsdf bsdf;
    material.bsdf(hit, bsdf);  // textures evaluated once per hit
    if (bsdf.lobeCount() > 0) {
        const DirectLightingResult direct =
            estimateDirectLighting(c.scene, c.accel, hit, bsdf, c.settings.shadow, key, state.scratch);
        L += direct.radiance;
        state.shadowRays += direct.shadowRays;
    }
    if (depth < c.settings.maxDepth) {
        for (int i = 0; i < bsdf.deltaCount(); ++i) {
            const DeltaLobe& lobe = bsdf.delta(i);
            const float next = throughput * lobe.weight.maxComponent();
            if (!(next >= c.settings.throughputCutoff)) continue;
            const Ray bounce = hit.spawnRay(lobe.wi);
            ++(lobe.transmission ? state.rays.refraction : state.rays.reflection);
            L += lobe.weight * radiance(c, bounce, depth + 1, next, hashWords(key, uint64_t(i) + 1), state, nullptr);
        }
    }
    // Hit from inside: the segment just travelled lay in this material (nested media are not
    // modelled), so its absorption applies to everything seen along it.
    if (!hit.frontFace) L = L * material.interiorTransmittance(hit.t * length(ray.d));
    return L;
}

// Position of camera sample s inside the pixel: jittered strata of the grid (a new
// stratification every grid.count() samples), or Owen-scrambled Sobol' points keyed by the
// pixel — both pure functions of (pixel, s, seed).
void cameraSampleOffset(const TileContext& c, uint64_t pixelKey, int s, SampleStream& stream, float& ox, float& oy) {
    const float jx = stream.next(), jy = stream.next();
    if (c.settings.cameraSampling == CameraSampling::Sobol)
        sobol2D(uint32_t(s), pixelKey, ox, oy);
    else
        c.grid.position(s % c.grid.count(), jx, jy, ox, oy);
}

FilmPixel renderPixel(const TileContext& c, int x, int y, ShadowScratch& scratch, RayCounts& rays) {
    const AovSet aovs = c.film.aovs();
    const AdaptiveSampling& adaptive = c.settings.adaptive;
    const int round = c.grid.count();
    // Sample indices [begin, end): a part of the grid's samples (without adaptivity: then
    // begin = 0), or rounds of the grid up to max_spp.
    const int begin = c.sampleBegin, end = adaptive.enabled ? std::max(round, adaptive.maxSpp) : c.sampleEnd;
    const uint64_t pixelKey = hashWords(c.settings.seed, uint64_t(uint32_t(x)) << 32 | uint32_t(y));
    FilmPixel px;
    px.depth = std::numeric_limits<float>::infinity();
    int hits = 0, s = begin;
    double sumY = 0, sumY2 = 0;  // luminance moments, for the error estimate and adaptivity
    SampleState state{scratch, rays};
    for (int target = std::min(begin + round, end);; target = std::min(target + round, end)) {
        for (; s < target; ++s) {
            SampleStream stream(hashWords(pixelKey, uint64_t(s)));
            float ox, oy;
            cameraSampleOffset(c, pixelKey, s, stream, ox, oy);
            const Ray ray = c.camera.generateRay(float(x) + ox, float(y) + oy);
            ++rays.camera;
            FirstHit first;
            const Color L = radiance(c, ray, 0, 1.0f, stream.nextBits(), state, &first);
            px.rgb += L;
            sumY += L.luminance();
            sumY2 += double(L.luminance()) * L.luminance();
            if (!first.hit) continue;
            ++hits;
            if (hasAov(aovs, Aov::Depth)) px.depth = std::min(px.depth, first.depth);
            if (hasAov(aovs, Aov::Normal)) px.normal += first.normal;
            if (hasAov(aovs, Aov::Albedo)) px.albedo += first.albedo;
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
    px.albedo *= invSpp;
    px.alpha = float(hits) * invSpp;
    px.samples = float(state.shadowRays) * invSpp;
    px.spp = float(spp);
    // The i.i.d. standard error; stratified samples have less, so it errs on the safe side.
    const double mean = sumY / spp;
    px.error = spp > 1 ? float(std::sqrt(std::max(0.0, sumY2 / spp - mean * mean) / (spp - 1))) : 0.0f;
    // A part of an spp split keeps its hits' mean normal unnormalised, so that penumbra merge can
    // weight the parts by their hits and normalise the sum, as the whole render does.
    if (hits > 0 && c.settings.splitParts > 1)
        px.normal *= 1.0f / float(hits);
    else if (hits > 0 && lengthSquared(px.normal) > 0)
        px.normal = normalize(px.normal);
    return px;
}

}  // namespace

RenderStats renderImage(const RenderScene& scene, const Accel& accel, const PerspectiveCamera& camera,
                        const RenderSettings& settings, Film& film, RenderProgress* progress) {
    const auto start = std::chrono::steady_clock::now();
    const PixelBounds window = film.dataWindow();
    const int tile = std::max(1, settings.tileSize);
    const int tilesX = (window.width() + tile - 1) / tile;
    const int tilesY = (window.height() + tile - 1) / tile;
    const size_t tileCount = size_t(tilesX) * size_t(tilesY);
    if (progress) progress->tilesTotal = tileCount;

    const StratumGrid grid = StratumGrid::forSpp(settings.spp);
    // Part k of K: samples ⌊k·n/K⌋ … ⌊(k+1)·n/K⌋ − 1 of the grid's n.
    const long long n = grid.count(), k = settings.splitPart, parts = std::max(1, settings.splitParts);
    const TileContext context{scene, accel, camera, settings, grid, int(n * k / parts), int(n * (k + 1) / parts), film};
    std::vector<RayCounts> tileRays(tileCount);
    parallelFor(tileCount, [&](size_t t) {
        const ScopedFlushDenormals ftz;
        const int x0 = window.x0 + int(t % size_t(tilesX)) * tile;
        const int y0 = window.y0 + int(t / size_t(tilesX)) * tile;
        RayCounts rays;
        ShadowScratch scratch;
        for (int y = y0; y < std::min(y0 + tile, window.y1); ++y)
            for (int x = x0; x < std::min(x0 + tile, window.x1); ++x) film.set(x, y, renderPixel(context, x, y, scratch, rays));
        tileRays[t] = rays;
        if (progress) progress->tilesDone.fetch_add(1, std::memory_order_relaxed);
    });

    RenderStats stats;
    for (const RayCounts& r : tileRays) stats.rays += r;
    stats.samplesPerPixel = context.grid.count();
    stats.sampleBegin = context.sampleBegin;
    stats.sampleEnd = context.sampleEnd;
    stats.meanSamplesPerPixel = double(stats.rays.camera) / double(std::max<size_t>(1, size_t(window.width()) * size_t(window.height())));
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    accel.checkErrors("rendering");
    return stats;
}

}  // namespace penumbra
