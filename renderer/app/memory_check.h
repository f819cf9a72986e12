// Before a render allocates its film: the memory it will need (the film with its AOV buffers,
// the images the EXR writer and the preview convert them into, Embree's BVH over the loaded
// geometry) against what this process can still get (core/memory.h). A render that cannot fit
// is refused with both figures, instead of dying of std::bad_alloc or the OOM killer hours in.
#pragma once

#include <cstddef>
#include <string>

#include "scene/loader.h"

namespace penumbra {

struct MemoryEstimate {
    size_t film = 0;        // pixels and AOV buffers (image/film.h)
    size_t conversion = 0;  // half-float planes for the EXR, RGBA floats and bytes for the preview
    size_t bvh = 0;         // Embree's buffers and BVH, estimated per primitive
    size_t total() const { return film + conversion + bvh; }
};

MemoryEstimate estimateRenderMemory(const LoadedScene& scene);

// Throws SceneError naming `scenePath` and /film when the estimate exceeds the headroom.
void checkRenderFitsMemory(const LoadedScene& scene, const std::string& scenePath);

}  // namespace penumbra
