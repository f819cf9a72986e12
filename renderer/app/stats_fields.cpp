#include "app/stats_fields.h"

#include <algorithm>

#include "app/signals.h"
#include "core/parallel.h"
#include "core/version.h"

namespace penumbra {

namespace {

// A field whose value is one number or string of the JobStats.
template <typename Get>
StatsField field(const char* path, const char* unit, const char* meaning, Get get) {
    return {path, unit, meaning, [get](JsonWriter& w, const JobStats& s) { w.value(get(s)); }};
}

// The shadow-ray histogram's bin b as the range of counts it holds ("0", "1", "2-3", "65536+").
std::string shadowBinLabel(int b) {
    if (b == 0) return "0";
    const uint64_t lo = uint64_t(1) << (b - 1), hi = (uint64_t(1) << b) - 1;
    if (b == WorkCounters::kShadowBins - 1) return std::to_string(lo) + "+";
    return lo == hi ? std::to_string(lo) : std::to_string(lo) + "-" + std::to_string(hi);
}

}  // namespace

const std::vector<StatsField>& statsFields() {
    static const std::vector<StatsField> fields = {
        field("penumbra_version", "", "the renderer's version", [](const JobStats&) { return kVersion; }),
        field("scene", "", "the scene file, as given", [](const JobStats& s) { return s.scene; }),
        field("output.exr", "", "the EXR written", [](const JobStats& s) { return s.exrPath; }),
        field("output.preview", "", "the preview written, or empty", [](const JobStats& s) { return s.previewPath; }),
        field("image.width", "pixels", "full image width", [](const JobStats& s) { return s.width; }),
        field("image.height", "pixels", "full image height", [](const JobStats& s) { return s.height; }),
        {"image.pixel_bounds", "pixels", "the rendered data window [x0, x1, y0, y1], half-open",
         [](JsonWriter& w, const JobStats& s) {
             w.beginArray().value(s.cropX0).value(s.cropX1).value(s.cropY0).value(s.cropY1).endArray();
         }},
        field("image.spp", "", "camera samples per pixel of the stratum grid", [](const JobStats& s) { return s.spp; }),
        field("image.mean_spp", "", "camera samples taken per pixel (differs with adaptive sampling)",
              [](const JobStats& s) { return s.meanSpp; }),
        {"target.error", "", "`render.target_error`, or null for a fixed spp",
         [](JsonWriter& w, const JobStats& s) { s.targetError > 0 ? w.value(s.targetError) : w.null(); }},
        {"target.estimated_relmse", "",
         "the image's relMSE estimated from the two halves of its samples when the render stopped (`image.spp` is "
         "the spp chosen), or null for a fixed spp",
         [](JsonWriter& w, const JobStats& s) {
             s.targetRounds.empty() ? w.null() : w.value(s.targetRounds.back().estimatedRelMse);
         }},
        {"target.rounds", "", "each round's `spp` so far and `estimated_relmse` (the first is the pilot); empty for a fixed spp",
         [](JsonWriter& w, const JobStats& s) {
             w.beginArray();
             for (const TargetRound& r : s.targetRounds)
                 w.beginObject().key("spp").value(r.spp).key("estimated_relmse").value(r.estimatedRelMse).endObject();
             w.endArray();
         }},
        field("threads", "", "worker threads", [](const JobStats& s) { return s.threads; }),
        {"per_thread", "s, tiles, rays",
         "one object per worker thread (0 is the main thread): `busy_seconds` inside tiles, `idle_seconds` the rest "
         "of the render, `tiles` run, `rays` traced",
         [](JsonWriter& w, const JobStats& s) {
             w.beginArray();
             for (const WorkerTotals& t : s.tiles.workers)
                 w.beginObject()
                     .key("busy_seconds").value(t.busySeconds)
                     .key("idle_seconds").value(std::max(0.0, s.tiles.seconds - t.busySeconds))
                     .key("tiles").value(t.tiles)
                     .key("rays").value(t.rays.total())
                     .endObject();
             w.endArray();
         }},
        field("load_balance.imbalance", "", "busy time of the busiest thread over the mean (1 is perfect balance)",
              [](const JobStats& s) { return s.tiles.imbalance(); }),
        field("load_balance.tail_seconds", "s", "from the moment the first thread ran out of tiles to the render's end",
              [](const JobStats& s) { return s.tiles.tailSeconds(); }),
        field("tiles.size", "pixels", "tile edge (`render.tile_size`)", [](const JobStats& s) { return s.grid.size; }),
        field("tiles.order", "", "`render.tile_order`", [](const JobStats& s) { return s.tileOrder; }),
        field("tiles.partitioner", "", "`render.partitioner`", [](const JobStats& s) { return s.partitioner; }),
        field("tiles.total", "tiles", "tiles of the data window", [](const JobStats& s) { return uint64_t(s.grid.count()); }),
        field("tiles.done", "tiles", "tiles the image holds (fewer than `total` after an interruption)",
              [](const JobStats& s) { return uint64_t(s.tiles.doneCount()); }),
        field("tiles.resumed", "tiles", "tiles restored from a checkpoint (`--resume`)",
              [](const JobStats& s) { return uint64_t(s.tilesResumed); }),
        field("interrupted_by", "", "the signal that interrupted the render (the EXR is partial), or empty",
              [](const JobStats& s) { return s.interruptSignal ? signalName(s.interruptSignal) : ""; }),
        field("checkpoint", "", "the checkpoint written (interrupted) or resumed from, or empty",
              [](const JobStats& s) { return s.checkpointPath; }),
        {"intersector_calls", "calls",
         "per geometry kind: `primitive_tests`, primitives the user-geometry callbacks tested (one per ray; null for "
         "triangles and quads, which Embree tests inside), and `hits`, closest hits shaded",
         [](JsonWriter& w, const JobStats& s) {
             const WorkCounters work = s.tiles.work();
             w.beginObject();
             for (size_t k = 0; k < s.kinds.size(); ++k) {
                 std::string key = s.kinds[k].name;
                 for (char& c : key) c = c == ' ' ? '_' : c;
                 w.key(key).beginObject().key("primitive_tests");
                 if (s.kinds[k].analytic)
                     w.value(work.primitiveTests[k]);
                 else
                     w.null();
                 w.key("hits").value(work.hits[k]).endObject();
             }
             w.endObject();
         }},
        {"shadow_rays_per_point", "shading points",
         "histogram of shadow rays per shading point: shading points by range of counts (`\"0\"`, `\"1\"`, "
         "`\"2-3\"`, `\"4-7\"`, …), empty ranges left out",
         [](JsonWriter& w, const JobStats& s) {
             const WorkCounters work = s.tiles.work();
             w.beginObject();
             for (int b = 0; b < WorkCounters::kShadowBins; ++b)
                 if (work.shadowRaysPerPoint[b] > 0) w.key(shadowBinLabel(b)).value(work.shadowRaysPerPoint[b]);
             w.endObject();
         }},
        field("embree.version", "", "Embree's version", [](const JobStats& s) { return s.embree.version; }),
        field("embree.isa", "", "the instruction set Embree traces with (the best both the CPU and the build support)",
              [](const JobStats& s) { return s.embree.isa; }),
        field("embree.supported_isas", "", "instruction sets of this CPU, as Embree names them",
              [](const JobStats& s) { return s.embree.supportedIsas; }),
        field("embree.compiled_isas", "", "instruction sets the Embree build was compiled for",
              [](const JobStats& s) { return s.embree.compiledIsas; }),
        field("embree.build", "", "Embree's compiler and build type", [](const JobStats& s) { return s.embree.build; }),
        field("embree.tasking", "", "Embree's tasking system", [](const JobStats& s) { return s.embree.tasking; }),
        field("embree.config", "", "the device configuration given (`--embree-config`)",
              [](const JobStats& s) { return s.embree.config; }),
        field("tbb.version", "", "TBB's runtime version", [](const JobStats&) { return tbbVersion(); }),
        field("tbb.allowed_cpus", "CPUs", "CPUs this process may run on (its affinity mask)",
              [](const JobStats&) { return allowedCpus(); }),
        field("tbb.pinned_threads", "", "whether worker w was pinned to the w-th allowed CPU (`--pin-threads`)",
              [](const JobStats& s) { return s.pinnedThreads; }),
        {"scene_size", "", "primitives of each kind present (`triangles`, `quads`, `light_quads`, `cylinders`, "
                           "`cones`, `spheres`, `disks`, `instances`), `instanced_primitives` (seen through "
                           "instances: each instance counts its prototype's), `prototype_<kind>` (stored once in "
                           "prototypes), and `lights`",
         [](JsonWriter& w, const JobStats& s) {
             w.beginObject();
             for (const auto& [kind, count] : s.primitives) {
                 std::string key = kind;
                 for (char& c : key) c = c == ' ' ? '_' : c;
                 w.key(key).value(uint64_t(count));
             }
             w.key("lights").value(uint64_t(s.lights)).endObject();
         }},
        field("seconds.load", "s", "reading and checking the scene file and its meshes",
              [](const JobStats& s) { return s.loadSeconds; }),
        field("seconds.build", "s", "building the BVH", [](const JobStats& s) { return s.buildSeconds; }),
        field("seconds.render", "s", "rendering the pixels", [](const JobStats& s) { return s.renderSeconds; }),
        field("seconds.write", "s", "writing the EXR and the preview", [](const JobStats& s) { return s.writeSeconds; }),
        field("rays.camera", "rays", "camera rays traced", [](const JobStats& s) { return s.rays.camera; }),
        field("rays.shadow", "rays", "shadow rays traced", [](const JobStats& s) { return s.rays.shadow; }),
        field("rays.reflection", "rays", "reflection rays traced", [](const JobStats& s) { return s.rays.reflection; }),
        field("rays.refraction", "rays", "refraction rays traced", [](const JobStats& s) { return s.rays.refraction; }),
        field("rays.total", "rays", "all rays traced", [](const JobStats& s) { return s.rays.total(); }),
        field("mrays_per_second", "Mrays/s", "all rays traced per second of rendering",
              [](const JobStats& s) { return s.mraysPerSecond(); }),
        field("samples.non_finite", "samples",
              "camera samples whose radiance was NaN or infinite (e.g. an overflow): dropped, each counted as black",
              [](const JobStats& s) { return s.rays.nonFiniteSamples; }),
        field("memory_bytes.peak_resident", "bytes", "the process's peak resident memory so far",
              [](const JobStats& s) { return uint64_t(s.peakBytes); }),
        field("memory_bytes.embree", "bytes", "what Embree holds for the scene (geometry buffers and BVH)",
              [](const JobStats& s) { return uint64_t(s.embreeBytes); }),
        field("memory_bytes.geometry", "bytes",
              "the geometry's own records (shapes, mesh vertices and indices — shared with Embree, not in its "
              "figure — instance placements), prototypes included",
              [](const JobStats& s) { return uint64_t(s.geometryBytes); }),
    };
    return fields;
}

}  // namespace penumbra
