// renderImage: renders the data window of a Film tile by tile in parallel.
// Every random number is keyed by (pixel, sample index, dimension, seed) in full-image pixel
// coordinates, so the result is bit-identical for any thread count, tile size and tile order,
// and a crop equals the same pixels of the full frame. The tiles (render.tile_size², in
// render.tile_order, handed out by render.partitioner) run through a TileScheduler
// (integrator/tile_scheduler.h), which records what each tile and each thread did, skips the
// tiles a resumed render restored, and stops on an interrupt request; each task writes only its
// own tile's pixels. The cost AOV is each pixel's time, read from the clock around the pixel
// (one clock read per pixel, only when the AOV is on).
#pragma once

#include <atomic>
#include <cstddef>
#include <vector>

#include "accel/accel.h"
#include "camera/camera.h"
#include "core/stats.h"
#include "image/film.h"
#include "integrator/sample_halves.h"
#include "integrator/tile_grid.h"
#include "integrator/tile_scheduler.h"
#include "scene/render_scene.h"

namespace penumbra {

// Shared with a progress reporter on another thread; written once per finished tile.
struct RenderProgress final : TileObserver {
    std::atomic<size_t> tilesDone{0};
    std::atomic<size_t> tilesTotal{0};

    void renderStarted(size_t tileCount, size_t alreadyDone) override {
        tilesDone = alreadyDone;
        tilesTotal = tileCount;
    }
    void tileFinished(size_t, const TileRecord&) override { tilesDone.fetch_add(1, std::memory_order_relaxed); }
};

// How to run a render (never what it renders).
struct RenderOptions {
    bool pinThreads = false;
    TileObserver* observer = nullptr;
    // Tiles already done, their pixels already in the film (a resumed render); null: none.
    const TileLog* resume = nullptr;
    // A round of a render in two halves (integrator/sample_halves.h): the samples it takes, added
    // to the film's earlier ones and to the halves' sums; null: the samples settings.spp says.
    SampleHalves* halves = nullptr;
};

// render.target_error: a round's end (camera samples per pixel so far) and the relMSE then estimated.
struct TargetRound {
    int spp = 0;
    double estimatedRelMse = 0;
};

struct RenderStats {
    RayCounts rays;                  // traced by this render (abandoned tiles included, restored ones not)
    double seconds = 0;              // this render's wall time (with the cost pre-pass of tile_order "cost")
    int samplesPerPixel = 0;         // camera samples per pixel before adaptivity (the stratum grid's count)
    int sampleBegin = 0, sampleEnd = 0;  // the part of them taken (render.spp_split; else 0 and samplesPerPixel)
    double meanSamplesPerPixel = 0;  // camera samples actually taken, per pixel
    TileLog log;                     // what every tile and thread did
    std::vector<TargetRound> rounds; // render.target_error's rounds (integrator/target_error.h), else empty
};

TileGrid tileGridOf(const Film& film, const RenderSettings& settings);

RenderStats renderImage(const RenderScene& scene, const Accel& accel, const PerspectiveCamera& camera,
                        const RenderSettings& settings, Film& film, const RenderOptions& options = {});

}  // namespace penumbra
