// renderSceneFile: load → build → render → write for one scene file, with timings and
// counts collected into JobStats for the closing summary and the --stats JSON.
// Throws Error (with file and key path or line:column) on any user-facing failure; then no
// output file has been created or changed. An interrupt request (core/interrupt.h) during the
// render ends it early: the EXR then holds the tiles done (its metadata says which) and a
// checkpoint is written beside it (integrator/checkpoint.h); JobStats::interruptSignal says so.
// With options.resume the render continues from that checkpoint, and a complete render
// removes the checkpoint beside its output.
#pragma once

#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "accel/accel.h"
#include "app/options.h"
#include "core/stats.h"
#include "integrator/renderer.h"
#include "integrator/tile_grid.h"
#include "integrator/tile_scheduler.h"

namespace penumbra {

struct JobStats {
    std::string scene;
    std::string exrPath, previewPath;
    int width = 0, height = 0;
    int cropX0 = 0, cropX1 = 0, cropY0 = 0, cropY1 = 0;
    int spp = 0;
    double meanSpp = 0;
    double targetError = 0;                // render.target_error, 0 for a fixed spp
    std::vector<TargetRound> targetRounds;  // its rounds (integrator/target_error.h)
    int threads = 0;
    std::vector<std::pair<std::string, size_t>> primitives;  // per kind of geometry, in first-seen order
    size_t lights = 0;
    double loadSeconds = 0, buildSeconds = 0, renderSeconds = 0, writeSeconds = 0;
    size_t embreeBytes = 0;
    size_t geometryBytes = 0;  // the geometry sets' own records (Geometry::recordBytes), prototypes included
    size_t peakBytes = 0;
    RayCounts rays;  // traced by this process (a resumed render's restored tiles not included)

    // When each phase ran, for the trace: "load", "build", "render", "write".
    struct Phase {
        const char* name;
        std::chrono::steady_clock::time_point start;
        double seconds;
    };
    std::vector<Phase> phases;
    TileGrid grid{PixelBounds{}, 16};
    TileLog tiles;                        // what every tile and worker did
    std::string tileOrder, partitioner;  // as the scene's render section names them
    bool pinnedThreads = false;
    std::vector<Accel::Kind> kinds;      // geometry kinds by WorkCounters slot
    EmbreeInfo embree;
    size_t tilesResumed = 0;     // restored from a checkpoint (--resume)
    int interruptSignal = 0;     // non-zero: interrupted; the EXR is partial and a checkpoint was written
    std::string checkpointPath;  // written (interrupted) or consumed (resumed), else empty

    void addPrimitives(const std::string& kind, size_t count);
    double mraysPerSecond() const { return renderSeconds > 0 ? double(rays.total()) / renderSeconds / 1e6 : 0; }
};

// `claimedOutputs`: the files earlier scenes of the batch wrote (app/output_check.h); this
// scene's are added. Null: a scene on its own.
JobStats renderSceneFile(const std::string& scenePath, const Options& options,
                         std::vector<std::string>* claimedOutputs = nullptr);
// --check: load and check the scene (every key, every mesh and bulk file), render nothing.
JobStats checkSceneFile(const std::string& scenePath, const Options& options);

}  // namespace penumbra
