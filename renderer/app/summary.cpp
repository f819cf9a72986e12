#include "app/summary.h"

#include <fmt/core.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/version.h"

namespace penumbra {

namespace {

constexpr double kMiB = 1024.0 * 1024.0;

std::string millions(uint64_t n) { return fmt::format("{:.2f}M", double(n) / 1e6); }

double mraysPerSecond(const JobStats& s) { return s.renderSeconds > 0 ? double(s.rays.total()) / s.renderSeconds / 1e6 : 0; }

// Primitive counts per kind (JSON keys are the kinds with spaces as underscores) and lights.
nlohmann::json sceneSize(const JobStats& s) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [kind, count] : s.primitives) {
        std::string key = kind;
        for (char& c : key) c = c == ' ' ? '_' : c;
        j[key] = count;
    }
    j["lights"] = s.lights;
    return j;
}

}  // namespace

void printSummary(const JobStats& s) {
    fmt::print(stderr, "Penumbra {}: {}\n", kVersion, s.scene);
    fmt::print(stderr, "  image      {}x{}, pixels [{},{})x[{},{}), {} spp (mean {:.1f}), {} threads\n", s.width, s.height,
               s.cropX0, s.cropX1, s.cropY0, s.cropY1, s.spp, s.meanSpp, s.threads);
    std::string sizes;
    for (const auto& [kind, count] : s.primitives) sizes += fmt::format("{} {}, ", kind, count);
    fmt::print(stderr, "  scene      {}lights {}\n", sizes, s.lights);
    fmt::print(stderr, "  load       {:8.3f} s\n", s.loadSeconds);
    fmt::print(stderr, "  BVH build  {:8.3f} s   Embree memory {:.1f} MiB\n", s.buildSeconds, double(s.embreeBytes) / kMiB);
    fmt::print(stderr, "  render     {:8.3f} s\n", s.renderSeconds);
    fmt::print(stderr, "  write      {:8.3f} s   {}{}\n", s.writeSeconds, s.exrPath,
               s.previewPath.empty() ? "" : ", " + s.previewPath);
    fmt::print(stderr, "  rays       camera {}, shadow {}, reflection {}, refraction {}; {:.1f} Mrays/s\n",
               millions(s.rays.camera), millions(s.rays.shadow), millions(s.rays.reflection),
               millions(s.rays.refraction), mraysPerSecond(s));
    fmt::print(stderr, "  memory     peak {:.1f} MiB\n", double(s.peakBytes) / kMiB);
}

std::string statsJson(const JobStats& s) {
    const nlohmann::json j = {
        {"penumbra_version", kVersion},
        {"scene", s.scene},
        {"output", {{"exr", s.exrPath}, {"preview", s.previewPath}}},
        {"image", {{"width", s.width}, {"height", s.height}, {"pixel_bounds", {s.cropX0, s.cropX1, s.cropY0, s.cropY1}}, {"spp", s.spp}, {"mean_spp", s.meanSpp}}},
        {"threads", s.threads},
        {"scene_size", sceneSize(s)},
        {"seconds", {{"load", s.loadSeconds}, {"build", s.buildSeconds}, {"render", s.renderSeconds}, {"write", s.writeSeconds}}},
        {"rays", {{"camera", s.rays.camera}, {"shadow", s.rays.shadow}, {"reflection", s.rays.reflection},
                  {"refraction", s.rays.refraction}, {"total", s.rays.total()}}},
        {"mrays_per_second", mraysPerSecond(s)},
        {"memory_bytes", {{"peak_resident", s.peakBytes}, {"embree", s.embreeBytes}}},
    };
    return j.dump(2);
}

}  // namespace penumbra
