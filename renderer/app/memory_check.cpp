#include "app/memory_check.h"

#include <fmt/core.h>

#include <algorithm>

#include "core/error.h"
#include "core/memory.h"
#include "image/aov.h"

namespace penumbra {

namespace {

// Embree's bytes per primitive, rounded up from measurements (README: 118–128 bytes per analytic
// shape and about 80 per triangle with the BVH, 174 per instance).
constexpr size_t kBvhBytesPerPrimitive = 128;
constexpr size_t kBvhBytesPerInstance = 192;

std::string gib(size_t bytes) { return fmt::format("{:.1f} GiB", double(bytes) / double(1ull << 30)); }

}  // namespace

MemoryEstimate estimateRenderMemory(const LoadedScene& scene) {
    const PixelBounds& window = scene.film.window;
    const size_t pixels = size_t(std::max(0, window.width())) * size_t(std::max(0, window.height()));
    MemoryEstimate e;
    const size_t groups = scene.scene.lightGroupNames.size();
    e.film = pixels * Film::bytesPerPixel(scene.output.aovs, groups);
    size_t channels = 4;  // RGBA
    for (const AovInfo& a : aovTable())
        if (hasAov(scene.output.aovs, a.aov) && a.type == ChannelType::Half)
            channels += a.channels.size() * (a.perLightGroup ? groups : 1);
    e.conversion = pixels * channels * 2;
    if (!scene.output.preview.empty()) e.conversion += pixels * (4 * sizeof(float) + 3);
    for (const std::unique_ptr<Geometry>& g : scene.scene.geometries)
        e.bvh += g->primitiveCount() *
                 (g->representation() == Representation::Instances ? kBvhBytesPerInstance : kBvhBytesPerPrimitive);
    for (const std::unique_ptr<Prototype>& p : scene.scene.prototypes)
        for (const std::unique_ptr<Geometry>& g : p->geometries) e.bvh += g->primitiveCount() * kBvhBytesPerPrimitive;
    return e;
}

void checkRenderFitsMemory(const LoadedScene& scene, const std::string& scenePath) {
    const MemoryEstimate e = estimateRenderMemory(scene);
    const MemoryHeadroom headroom = memoryHeadroom();
    if (e.total() <= headroom.bytes) return;
    throw SceneError(excerpt(scenePath, 100),
                     fmt::format("/film: a {}x{} render needs about {} (film and AOVs {}, EXR and preview conversion {}, "
                                 "BVH {}) but only {} can be had ({}); render fewer pixels (film.pixel_bounds, "
                                 "--cropwindow, or tiles of the image) or fewer AOVs",
                                 scene.film.window.width(), scene.film.window.height(), gib(e.total()), gib(e.film),
                                 gib(e.conversion), gib(e.bvh), gib(headroom.bytes), headroom.limitedBy));
}

}  // namespace penumbra
