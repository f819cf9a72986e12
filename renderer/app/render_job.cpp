#include "app/render_job.h"

#include <chrono>
#include <cstring>
#include <filesystem>

#include "accel/accel.h"
#include "app/memory_check.h"
#include "app/output_check.h"
#include "app/progress.h"
#include "app/signals.h"
#include "core/file.h"
#include "core/error.h"
#include "core/memory.h"
#include "core/parallel.h"
#include "core/version.h"
#include "geometry/instance_set.h"
#include "image/atomic_file.h"
#include "image/exr_writer.h"
#include "image/preview.h"
#include "integrator/checkpoint.h"
#include "integrator/renderer.h"
#include "integrator/target_error.h"
#include "math/hash.h"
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
    stats.threads = parallelWorkers();  // -t beyond the hardware threads gets the hardware threads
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

namespace {

// What a checkpoint must match to be resumed: anything that could change a pixel. Files the scene
// names (meshes, bulk sets) enter through what the geometry holds: mesh vertices and indices,
// and every analytic primitive's and instance's bounds.
RenderFingerprint fingerprintOf(const std::string& scenePath, const Options& options, const RenderScene& scene) {
    const std::string text = readInputFile(scenePath, "scene file");
    std::string flags;
    for (const std::string& o : options.overrides) flags += o + '\0';
    uint64_t geometry = 0;
    auto hashBounds = [&](const Bounds3& b) { geometry = hashBytes(&b, sizeof b, geometry); };
    for (const std::unique_ptr<Geometry>& g : scene.geometries) {
        geometry = hashBytes(g->kind(), std::strlen(g->kind()), hashWords(geometry, g->primitiveCount()));
        switch (g->representation()) {
            case Representation::Triangles:
            case Representation::Quads: {
                const IndexedBuffers b = static_cast<const NativeGeometry&>(*g).buffers();
                const size_t perPrimitive = g->representation() == Representation::Triangles ? 3 : 4;
                geometry = hashBytes(b.positions, b.vertexCount * sizeof(Vec3), geometry);
                geometry = hashBytes(b.indices, b.primitiveCount * perPrimitive * sizeof(uint32_t), geometry);
                break;
            }
            case Representation::Analytic:
                for (uint32_t p = 0; p < g->primitiveCount(); ++p) hashBounds(static_cast<const AnalyticGeometry&>(*g).bounds(p));
                break;
            case Representation::Instances:
                for (uint32_t i = 0; i < g->primitiveCount(); ++i) hashBounds(static_cast<const InstanceSet&>(*g).bounds(i));
                break;
        }
    }
    return {{"Penumbra version", hashBytes(kVersion, std::strlen(kVersion))},
            {"scene file", hashBytes(text.data(), text.size())},
            {"scene-changing flags (--set, --spp, --resolution, -o, ...)", hashBytes(flags.data(), flags.size())},
            {"geometry (a mesh or bulk file changed)", geometry}};
}

const char* tileOrderName(TileOrder order) {
    switch (order) {
        case TileOrder::Scanline: return "scanline";
        case TileOrder::Spiral: return "spiral";
        case TileOrder::Morton: return "morton";
        case TileOrder::Hilbert: return "hilbert";
        case TileOrder::CostFirst: return "cost";
    }
    return "";
}

const char* partitionerName(Partitioner p) {
    switch (p) {
        case Partitioner::Simple: return "simple";
        case Partitioner::Auto: return "auto";
        case Partitioner::Static: return "static";
        case Partitioner::Queue: return "queue";
    }
    return "";
}

}  // namespace

JobStats renderSceneFile(const std::string& scenePath, const Options& options, std::vector<std::string>* claimedOutputs) {
    JobStats stats;
    auto start = std::chrono::steady_clock::now();
    const LoadedScene loaded = load(scenePath, options, stats);
    stats.phases.push_back({"load", start, stats.loadSeconds});
    const RenderScene& scene = loaded.scene;
    checkRenderFitsMemory(loaded, scenePath);
    std::vector<std::string> ownClaims;
    checkOutputs(loaded, scenePath, checkpointPathFor(loaded.output.path), partialPathFor(loaded.output.path), options,
                 claimedOutputs ? *claimedOutputs : ownClaims);

    start = std::chrono::steady_clock::now();
    const Accel accel(scene.geometries, options.embreeConfig);
    stats.buildSeconds = accel.buildSeconds();
    stats.phases.push_back({"build", start, secondsSince(start)});
    stats.embreeBytes = accel.embreeBytes();
    stats.kinds = accel.kinds();
    stats.embree = accel.embreeInfo();

    const FilmSettings& filmSettings = loaded.film;
    stats.cropX0 = filmSettings.window.x0;
    stats.cropX1 = filmSettings.window.x1;
    stats.cropY0 = filmSettings.window.y0;
    stats.cropY1 = filmSettings.window.y1;
    const PerspectiveCamera camera(loaded.camera, filmSettings.width, filmSettings.height);
    Film film(filmSettings.width, filmSettings.height, filmSettings.window, loaded.output.aovs, scene.lightGroupNames);
    stats.grid = tileGridOf(film, loaded.render);
    stats.tileOrder = tileOrderName(loaded.render.tileOrder);
    stats.partitioner = partitionerName(loaded.render.partitioner);
    stats.pinnedThreads = options.pinThreads;

    PreviewOptions preview;
    preview.ocioConfigPath = options.ocioConfig;
    preview.display = loaded.output.display;
    preview.view = loaded.output.view;
    if (!loaded.output.preview.empty()) checkPreview(loaded.output.preview, preview);

    const std::string checkpoint = checkpointPathFor(loaded.output.path);
    RenderProgress progress;
    RenderOptions run;
    run.pinThreads = options.pinThreads;
    run.observer = &progress;
    TileLog restored;
    const bool toTarget = loaded.render.targetError > 0;
    if (options.resume) {
        // A round's pixels hold the halves' sums only in memory: there is nothing to resume from.
        if (toTarget)
            throw Error(scenePath + ": --resume cannot continue a render.target_error render (its interrupted render "
                                    "writes no checkpoint); render it again");
        restored = readCheckpoint(checkpoint, fingerprintOf(scenePath, options, scene), film, stats.grid);
        run.resume = &restored;
        stats.tilesResumed = restored.doneCount();
        stats.checkpointPath = checkpoint;
    }

    start = std::chrono::steady_clock::now();
    ProgressReporter reporter(progress, scenePath, !options.quiet);
    RenderStats render = toTarget ? renderToTarget(scene, accel, camera, loaded.render, film, run)
                                  : renderImage(scene, accel, camera, loaded.render, film, run);
    reporter.stop();
    stats.phases.push_back({"render", start, render.seconds});
    stats.renderSeconds = render.seconds;
    stats.rays = render.rays;
    stats.spp = render.samplesPerPixel;
    stats.meanSpp = render.meanSamplesPerPixel;
    stats.targetError = loaded.render.targetError;
    stats.targetRounds = render.rounds;
    stats.tiles = std::move(render.log);
    stats.interruptSignal = stats.tiles.interrupted ? stats.tiles.interruptSignal : 0;

    start = std::chrono::steady_clock::now();
    if (stats.interruptSignal && stats.tiles.doneCount() == 0) {
        // Nothing rendered: an existing output stays as it was, and there is nothing to resume.
        stats.writeSeconds = secondsSince(start);
        stats.peakBytes = peakResidentBytes();
        return stats;
    }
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
    meta.targetError = loaded.render.targetError;
    if (!render.rounds.empty()) meta.estimatedRelMse = render.rounds.back().estimatedRelMse;
    meta.tile = filmSettings.tile;
    meta.tileSize = stats.grid.size;
    meta.tilesTotal = stats.grid.count();
    meta.tilesDoneCount = stats.tiles.doneCount();
    meta.tilesDone = stats.tiles.doneRanges();
    if (stats.interruptSignal) meta.interruptedBy = signalName(stats.interruptSignal);
    if (hasAov(film.aovs(), Aov::CryptoMaterial)) meta.cryptomatte.push_back({"CryptoMaterial", scene.materialNames});
    if (hasAov(film.aovs(), Aov::CryptoObject)) meta.cryptomatte.push_back({"CryptoObject", scene.objects.all()});
    // The EXR, the preview and the checkpoint are staged and committed together: any failure
    // before the commit leaves every existing output as it was (image/atomic_file.h).
    // An interrupted render's image is partial: it goes beside the output, never over it.
    OutputStage outputs;
    const std::string exrPath = stats.interruptSignal ? partialPathFor(loaded.output.path) : loaded.output.path;
    writeExr(exrPath, film, meta, loaded.output.exr, &outputs);
    if (!loaded.output.preview.empty()) writePreview(loaded.output.preview, film, preview, &outputs);
    if (stats.interruptSignal && !toTarget)
        writeCheckpoint(checkpoint, fingerprintOf(scenePath, options, scene), film, stats.grid, stats.tiles, &outputs);
    outputs.commit();
    stats.exrPath = exrPath;
    stats.previewPath = loaded.output.preview;
    if (stats.interruptSignal) {
        if (!toTarget) stats.checkpointPath = checkpoint;
    } else {
        // The image is complete: a checkpoint or partial image beside it belongs to no image any more.
        std::error_code ignored;
        std::filesystem::remove(checkpoint, ignored);
        std::filesystem::remove(partialPathFor(loaded.output.path), ignored);
    }
    stats.writeSeconds = secondsSince(start);
    stats.phases.push_back({"write", start, stats.writeSeconds});
    stats.peakBytes = peakResidentBytes();
    return stats;
}

}  // namespace penumbra
