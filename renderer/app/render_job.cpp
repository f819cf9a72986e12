#include "app/render_job.h"

#include <chrono>

#include "accel/accel.h"
#include "app/memory_check.h"
#include "app/progress.h"
#include "core/memory.h"
#include "core/parallel.h"
#include "core/version.h"
#include "image/exr_writer.h"
#include "image/preview.h"
#include "integrator/renderer.h"
#include "scene/loader.h"

namespace penumbra {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void JobStats::addPrimitives(const std::string& kind, size_t count) {
    for (auto& [k, n] : primitives)
        if (k == kind) {
            n += count;
            return;
        }
    primitives.emplace_back(kind, count);
}

namespace {

// Loads the scene into `stats`'s scene figures.
LoadedScene load(const std::string& scenePath, const Options& options, JobStats& stats) {
    stats.scene = scenePath;
    stats.threads = options.threads > 0 ? options.threads : hardwareThreads();
    const auto start = std::chrono::steady_clock::now();
    LoadedScene loaded = loadScene(scenePath, options.overrides);
    stats.loadSeconds = secondsSince(start);
    for (const std::unique_ptr<Geometry>& g : loaded.scene.geometries) {
        stats.addPrimitives(g->kind(), g->primitiveCount());
        stats.geometryBytes += g->recordBytes();
        if (g->representation() == Representation::Instances) {
            const auto& set = static_cast<const InstanceSet&>(*g);
            stats.addPrimitives("instanced primitives", set.primitiveCount() * set.prototype().primitiveCount());
        }
    }
    for (const std::unique_ptr<Prototype>& p : loaded.scene.prototypes)
        for (const std::unique_ptr<Geometry>& g : p->geometries) {
            stats.addPrimitives(std::string("prototype ") + g->kind(), g->primitiveCount());
            stats.geometryBytes += g->recordBytes();
        }
    stats.lights = loaded.scene.lights.size();
    stats.width = loaded.film.width;
    stats.height = loaded.film.height;
    return loaded;
}

}  // namespace

JobStats checkSceneFile(const std::string& scenePath, const Options& options) {
    JobStats stats;
    load(scenePath, options, stats);
    stats.peakBytes = peakResidentBytes();
    return stats;
}

JobStats renderSceneFile(const std::string& scenePath, const Options& options) {
    JobStats stats;
    const LoadedScene loaded = load(scenePath, options, stats);
    const RenderScene& scene = loaded.scene;
    checkRenderFitsMemory(loaded, scenePath);
    auto start = std::chrono::steady_clock::now();

    const Accel accel(scene.geometries);
    stats.buildSeconds = accel.buildSeconds();
    stats.embreeBytes = accel.embreeBytes();

    const FilmSettings& filmSettings = loaded.film;
    stats.cropX0 = filmSettings.window.x0;
    stats.cropX1 = filmSettings.window.x1;
    stats.cropY0 = filmSettings.window.y0;
    stats.cropY1 = filmSettings.window.y1;
    const PerspectiveCamera camera(loaded.camera, filmSettings.width, filmSettings.height);
    Film film(filmSettings.width, filmSettings.height, filmSettings.window, loaded.output.aovs);

    PreviewOptions preview;
    preview.ocioConfigPath = options.ocioConfig;
    preview.display = loaded.output.display;
    preview.view = loaded.output.view;
    if (!loaded.output.preview.empty()) checkPreview(loaded.output.preview, preview);

    RenderProgress progress;
    ProgressReporter reporter(progress, scenePath, !options.quiet);
    const RenderStats render = renderImage(scene, accel, camera, loaded.render, film, &progress);
    reporter.stop();
    stats.renderSeconds = render.seconds;
    stats.rays = render.rays;
    stats.spp = render.samplesPerPixel;
    stats.meanSpp = render.meanSamplesPerPixel;

    start = std::chrono::steady_clock::now();
    ImageMetadata meta;
    meta.software = std::string("Penumbra ") + kVersion;
    meta.renderSeconds = render.seconds;
    meta.spp = render.samplesPerPixel;
    meta.seed = loaded.render.seed;
    meta.worldToCamera = camera.cameraFromWorld().matrix();
    meta.worldToNDC = camera.ndcFromWorld();
    meta.sceneFile = scenePath;
    meta.sceneHash = loaded.sceneHash;
    meta.sampleBegin = render.sampleBegin;
    meta.sampleEnd = render.sampleEnd;
    meta.tile = filmSettings.tile;
    writeExr(loaded.output.path, film, meta, loaded.output.exr);
    stats.exrPath = loaded.output.path;
    if (!loaded.output.preview.empty()) {
        writePreview(loaded.output.preview, film, preview);
        stats.previewPath = loaded.output.preview;
    }
    stats.writeSeconds = secondsSince(start);
    stats.peakBytes = peakResidentBytes();
    return stats;
}

}  // namespace penumbra
