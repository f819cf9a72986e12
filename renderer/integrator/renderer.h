// renderImage: renders the data window of a Film tile by tile in parallel.
// Every random number is keyed by (pixel, sample index, dimension, seed) in full-image pixel
// coordinates, so the result is bit-identical for any thread count and tile order, and a crop
// equals the same pixels of the full frame. Tiles are tileSize² pixels; each task writes only
// its own tile's pixels and its own slot of the per-tile ray counts.
#pragma once

#include <atomic>
#include <cstddef>

#include "accel/accel.h"
#include "camera/camera.h"
#include "core/stats.h"
#include "image/film.h"
#include "scene/render_scene.h"

namespace penumbra {

// Shared with a progress reporter on another thread; written once per finished tile.
struct RenderProgress {
    std::atomic<size_t> tilesDone{0};
    std::atomic<size_t> tilesTotal{0};
};

struct RenderStats {
    RayCounts rays;
    double seconds = 0;
    int samplesPerPixel = 0;         // camera samples per pixel before adaptivity (the stratum grid's count)
    int sampleBegin = 0, sampleEnd = 0;  // the part of them taken (render.spp_split; else 0 and samplesPerPixel)
    double meanSamplesPerPixel = 0;  // camera samples actually taken, per pixel
};

RenderStats renderImage(const RenderScene& scene, const Accel& accel, const PerspectiveCamera& camera,
                        const RenderSettings& settings, Film& film, RenderProgress* progress = nullptr);

}  // namespace penumbra
