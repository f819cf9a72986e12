#include "integrator/renderer.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <vector>

#include "core/fpu.h"
#include "core/parallel.h"
#include "integrator/direct_lighting.h"
#include "integrator/pixel_sampler.h"
#include "math/hash.h"

namespace penumbra {

namespace {

struct TileContext {
    const RenderScene& scene;
    const Accel& accel;
    const PerspectiveCamera& camera;
    const RenderSettings& settings;
    StratumGrid grid;
    Film& film;
};

FilmPixel renderPixel(const TileContext& c, int x, int y, ShadowScratch& scratch, RayCounts& rays) {
    const int spp = c.grid.count();
    const AovSet aovs = c.film.aovs();
    FilmPixel px;
    px.depth = std::numeric_limits<float>::infinity();
    int hits = 0;
    float shadowRays = 0;
    for (int s = 0; s < spp; ++s) {
        const uint64_t sampleKey = hashWords(c.settings.seed, uint64_t(uint32_t(x)) << 32 | uint32_t(y), uint64_t(s));
        SampleStream stream(sampleKey);
        float ox, oy;
        const float jx = stream.next(), jy = stream.next();
        c.grid.position(s, jx, jy, ox, oy);
        const Ray ray = c.camera.generateRay(float(x) + ox, float(y) + oy);
        ++rays.camera;
        HitRecord record;
        if (!c.accel.intersect(ray, record)) continue;
        const SurfaceHit hit = c.accel.surfaceHit(ray, record);
        ++hits;
        if (hasAov(aovs, Aov::Depth)) px.depth = std::min(px.depth, c.camera.depth(hit.p));
        if (hasAov(aovs, Aov::Normal)) px.normal += hit.ns;
        if (hit.light >= 0) {
            px.rgb += c.scene.lights[size_t(hit.light)]->emitted(hit.wo);
            continue;
        }
        const Material& material = *c.scene.materials[hit.material];
        if (hasAov(aovs, Aov::Albedo)) px.albedo += material.albedo(hit);
        const DirectLightingResult direct =
            estimateDirectLighting(c.scene, c.accel, hit, material, c.settings.shadow, stream.nextBits(), scratch);
        px.rgb += direct.radiance;
        rays.shadow += uint64_t(direct.shadowRays);
        shadowRays += float(direct.shadowRays);
    }
    const float invSpp = 1.0f / float(spp);
    px.rgb *= invSpp;
    px.albedo *= invSpp;
    px.alpha = float(hits) * invSpp;
    px.samples = shadowRays * invSpp;
    if (hits > 0 && lengthSquared(px.normal) > 0) px.normal = normalize(px.normal);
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

    const TileContext context{scene, accel, camera, settings, StratumGrid::forSpp(settings.spp), film};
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
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

}  // namespace penumbra
