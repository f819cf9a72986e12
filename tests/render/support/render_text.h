// Test support: render a scene given as JSON text, in memory (no files), with a thread limit
// (to render.target_error when the scene sets it).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "image/film.h"
#include "integrator/renderer.h"
#include "scene/loader.h"

namespace penumbra {

struct Rendered {
    LoadedScene scene;
    std::unique_ptr<Film> film;
    RenderStats stats;
};

Rendered renderText(const std::string& json, const std::vector<std::string>& overrides = {}, int threads = 0);

// Raster (px, py) → the point where the camera ray meets the plane y = 0 (for top-down
// cameras in analytic tests; computed from the camera alone, not by the renderer's tracer).
Vec3d floorPoint(const PerspectiveCamera& camera, double px, double py);

}  // namespace penumbra
