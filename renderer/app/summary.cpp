#include "app/summary.h"

#include <fmt/core.h>

#include <cstdio>

#include "app/signals.h"
#include "app/stats_fields.h"
#include "core/json_writer.h"
#include "core/version.h"

namespace penumbra {

namespace {

constexpr double kMiB = 1024.0 * 1024.0;

std::string millions(uint64_t n) { return fmt::format("{:.2f}M", double(n) / 1e6); }

}  // namespace

void printCheckSummary(const JobStats& s) {
    std::string sizes;
    for (const auto& [kind, count] : s.primitives) sizes += fmt::format("{} {}, ", kind, count);
    fmt::print(stderr, "{}: ok ({}lights {}; {}x{}); loaded in {:.3f} s, peak {:.1f} MiB\n", s.scene, sizes, s.lights,
               s.width, s.height, s.loadSeconds, double(s.peakBytes) / kMiB);
}

void printSummary(const JobStats& s) {
    fmt::print(stderr, "Penumbra {}: {}\n", kVersion, s.scene);
    fmt::print(stderr, "  image      {}x{}, pixels [{},{})x[{},{}), {} spp (mean {:.1f}), {} threads\n", s.width, s.height,
               s.cropX0, s.cropX1, s.cropY0, s.cropY1, s.spp, s.meanSpp, s.threads);
    if (!s.targetRounds.empty())
        fmt::print(stderr, "  target     relMSE {:.3g}: estimated {:.3g} at {} spp after {} rounds\n", s.targetError,
                   s.targetRounds.back().estimatedRelMse, s.targetRounds.back().spp, s.targetRounds.size());
    std::string sizes;
    for (const auto& [kind, count] : s.primitives) sizes += fmt::format("{} {}, ", kind, count);
    fmt::print(stderr, "  scene      {}lights {}\n", sizes, s.lights);
    fmt::print(stderr, "  load       {:8.3f} s\n", s.loadSeconds);
    fmt::print(stderr, "  BVH build  {:8.3f} s   Embree memory {:.1f} MiB, geometry records {:.1f} MiB\n", s.buildSeconds,
               double(s.embreeBytes) / kMiB, double(s.geometryBytes) / kMiB);
    fmt::print(stderr, "  render     {:8.3f} s   {} tiles of {} px ({}, {}){}\n", s.renderSeconds, s.grid.count(), s.grid.size,
               s.tileOrder, s.partitioner,
               s.tilesResumed ? fmt::format(", {} resumed from {}", s.tilesResumed, s.checkpointPath) : "");
    std::string busy;
    for (const WorkerTotals& w : s.tiles.workers) busy += fmt::format("{}{:.3f}", busy.empty() ? "" : "/", w.busySeconds);
    fmt::print(stderr, "  threads    busy {} s, imbalance {:.3f}, tail {:.3f} s; Embree {} {}\n", busy, s.tiles.imbalance(),
               s.tiles.tailSeconds(), s.embree.version, s.embree.isa);
    fmt::print(stderr, "  write      {:8.3f} s   {}{}\n", s.writeSeconds, s.exrPath,
               s.previewPath.empty() ? "" : ", " + s.previewPath);
    fmt::print(stderr, "  rays       camera {}, shadow {}, reflection {}, refraction {}; {:.1f} Mrays/s\n",
               millions(s.rays.camera), millions(s.rays.shadow), millions(s.rays.reflection),
               millions(s.rays.refraction), s.mraysPerSecond());
    if (s.rays.nonFiniteSamples > 0)
        fmt::print(stderr, "  dropped    {} camera samples whose radiance was not finite (counted as black)\n",
                   s.rays.nonFiniteSamples);
    fmt::print(stderr, "  memory     peak {:.1f} MiB\n", double(s.peakBytes) / kMiB);
    if (s.interruptSignal && s.checkpointPath.empty())  // render.target_error writes none
        fmt::print(stderr, "  interrupted by {}: {} of {} tiles of the last round in {}, no checkpoint\n",
                   signalName(s.interruptSignal), s.tiles.doneCount(), s.grid.count(), s.exrPath);
    else if (s.interruptSignal)
        fmt::print(stderr, "  interrupted by {}: {} of {} tiles in {}, checkpoint {}; `--resume` continues\n",
                   signalName(s.interruptSignal), s.tiles.doneCount(), s.grid.count(), s.exrPath, s.checkpointPath);
}

std::string statsJson(const JobStats& s) {
    JsonWriter w;
    w.beginObject();
    std::vector<std::string> open;  // the nested objects of the current field's path
    for (const StatsField& f : statsFields()) {
        std::vector<std::string> path;
        for (size_t start = 0;;) {
            const size_t dot = std::string_view(f.path).find('.', start);
            path.emplace_back(std::string_view(f.path).substr(start, dot - start));
            if (dot == std::string_view::npos) break;
            start = dot + 1;
        }
        size_t common = 0;
        while (common < open.size() && common + 1 < path.size() && open[common] == path[common]) ++common;
        for (; open.size() > common; open.pop_back()) w.endObject();
        for (; open.size() + 1 < path.size(); open.push_back(path[open.size()])) w.key(path[open.size()]).beginObject();
        w.key(path.back());
        f.write(w, s);
    }
    for (; !open.empty(); open.pop_back()) w.endObject();
    w.endObject();
    return w.text();
}

}  // namespace penumbra
