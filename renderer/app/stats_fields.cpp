#include "app/stats_fields.h"

#include "core/version.h"

namespace penumbra {

namespace {

// A field whose value is one number or string of the JobStats.
template <typename Get>
StatsField field(const char* path, const char* unit, const char* meaning, Get get) {
    return {path, unit, meaning, [get](JsonWriter& w, const JobStats& s) { w.value(get(s)); }};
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
        field("threads", "", "worker threads", [](const JobStats& s) { return s.threads; }),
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
