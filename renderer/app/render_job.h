// renderSceneFile: load → build → render → write for one scene file, with timings and
// counts collected into JobStats for the closing summary and the --stats JSON.
// Throws Error (with file and key path or line:column) on any user-facing failure; then no
// output file has been created or changed.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/options.h"
#include "core/stats.h"

namespace penumbra {

struct JobStats {
    std::string scene;
    std::string exrPath, previewPath;
    int width = 0, height = 0;
    int cropX0 = 0, cropX1 = 0, cropY0 = 0, cropY1 = 0;
    int spp = 0;
    double meanSpp = 0;
    int threads = 0;
    std::vector<std::pair<std::string, size_t>> primitives;  // per kind of geometry, in first-seen order
    size_t lights = 0;
    double loadSeconds = 0, buildSeconds = 0, renderSeconds = 0, writeSeconds = 0;
    size_t embreeBytes = 0;
    size_t geometryBytes = 0;  // the geometry sets' own records (Geometry::recordBytes), prototypes included
    size_t peakBytes = 0;
    RayCounts rays;

    void addPrimitives(const std::string& kind, size_t count);
    double mraysPerSecond() const { return renderSeconds > 0 ? double(rays.total()) / renderSeconds / 1e6 : 0; }
};

JobStats renderSceneFile(const std::string& scenePath, const Options& options);
// --check: load and check the scene (every key, every mesh and bulk file), render nothing.
JobStats checkSceneFile(const std::string& scenePath, const Options& options);

}  // namespace penumbra
