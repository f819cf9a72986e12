// The AOVs (arbitrary output variables) a render can write beside the beauty: each one's name in
// scene files and on the command line (`output.aovs`, `--aovs`), its EXR channels, their pixel
// type and what they hold. The one list behind the parser, the EXR writer's channel names,
// `penumbra --describe aovs` and the AOV table of scenes/README.md.
#pragma once

#include <string>
#include <vector>

#include "core/check.h"
#include "image/film.h"

namespace penumbra {

enum class ChannelType { Half, Float };

// How penumbra merge combines the parts of an spp split (render.spp_split), a part of m of the n
// samples weighing m/n: the mean of the parts (what the whole render's average over samples is),
// their minimum, their sum, the sum of the parts' direction sums normalised (a part of a split
// writes the mean of its hits' normals, not normalised; its hits are A × m), or the standard
// error of the pooled samples (from each part's mean luminance and standard error), or a
// Cryptomatte's ranked coverage: each id's coverage summed over the parts (weighted m/n), re-ranked,
// the top kCryptomatteRanks kept. Refused: not mergeable from spp parts (nearest-hit values,
// ratios): penumbra merge stops with an error naming the channel (tiles, which it copies, merge
// like any channel).
enum class PartsMerge { Mean, Minimum, Sum, Direction, StandardError, RankedCoverage, Refused };

// A per-light-group AOV's channel names hold "{}" where the group's name goes ("light_{}.R").
struct AovInfo {
    Aov aov;
    const char* name;
    std::vector<const char*> channels;
    ChannelType type;
    PartsMerge partsMerge;
    const char* meaning;
    bool perLightGroup = false;
    bool layer = false;  // in the film's interleaved compositing buffer (image/film.h)
};

// Types: depth stays float (half's 11-bit mantissa is too coarse for depth compositing); counts
// can exceed half's exact-integer range (2048), so float; normals and albedo are half.
inline const std::vector<AovInfo>& aovTable() {
    static const std::vector<AovInfo> table = {
        {Aov::Depth, "depth", {"Z"}, ChannelType::Float, PartsMerge::Minimum,
         "camera-space depth (distance along the view axis) of the nearest sample's hit; +inf where nothing was hit"},
        {Aov::Normal, "normal", {"N.X", "N.Y", "N.Z"}, ChannelType::Half, PartsMerge::Direction,
         "world-space shading normal, facing the camera, averaged over the pixel's hits and normalised (in one part of "
         "an spp split: not normalised, for `penumbra merge`)"},
        {Aov::Albedo, "albedo", {"albedo.R", "albedo.G", "albedo.B"}, ChannelType::Half, PartsMerge::Mean,
         "material albedo, box-filtered (lights count as 0)"},
        {Aov::Samples, "samples", {"samples.Y"}, ChannelType::Float, PartsMerge::Mean,
         "shadow rays per camera sample, pixel average — where the adaptive sampler spent its rays"},
        {Aov::Spp, "spp", {"spp.Y"}, ChannelType::Float, PartsMerge::Sum,
         "camera samples taken in the pixel (varies with `render.adaptive`)"},
        {Aov::Error, "error", {"error.Y"}, ChannelType::Float, PartsMerge::StandardError,
         "standard error of the pixel's luminance, from its samples' spread (the i.i.d. formula: an overestimate for "
         "stratified samples)"},
        {Aov::Cost, "cost", {"cost.Y"}, ChannelType::Float, PartsMerge::Sum,
         "seconds the render thread spent on the pixel, timed per pixel (a heat map of where the time went; sums to "
         "the threads' busy time; not deterministic)"},
        {Aov::DiffuseDirect, "diffuse_direct", {"diffuse_direct.R", "diffuse_direct.G", "diffuse_direct.B"},
         ChannelType::Half, PartsMerge::Mean, "light from the lights reflected by the first hit's diffuse (Lambert) lobes", false, true},
        {Aov::SpecularDirect, "specular_direct", {"specular_direct.R", "specular_direct.G", "specular_direct.B"},
         ChannelType::Half, PartsMerge::Mean, "light from the lights reflected by the first hit's glossy (Phong) lobes", false, true},
        {Aov::Reflection, "reflection", {"reflection.R", "reflection.G", "reflection.B"}, ChannelType::Half, PartsMerge::Mean,
         "everything seen in the first hit's mirror reflection (mirror, glass, `whitted` kr), weighted by it", false,
         true},
        {Aov::Transmission, "transmission", {"transmission.R", "transmission.G", "transmission.B"}, ChannelType::Half, PartsMerge::Mean,
         "everything seen through the first hit's refraction (glass, `whitted` kt), weighted by it", false, true},
        {Aov::Emission, "emission", {"emission.R", "emission.G", "emission.B"}, ChannelType::Half, PartsMerge::Mean,
         "lights seen directly by camera rays; the five light-path AOVs above sum to R, G, B", false, true},
        {Aov::LightGroups, "light_groups", {"light_{}.R", "light_{}.G", "light_{}.B"}, ChannelType::Half, PartsMerge::Mean,
         "the beauty of each light group (`group` of a light), one layer per group; they sum to R, G, B", true, true},
        {Aov::Shadow, "shadow",
         {"shadowed_{}.R", "shadowed_{}.G", "shadowed_{}.B", "unshadowed_{}.R", "unshadowed_{}.G", "unshadowed_{}.B",
          "shadow_{}.Y"},
         ChannelType::Half, PartsMerge::Refused,
         "per light group, the first hit's direct light with shadows (`shadowed_`) and without (`unshadowed_`: closed "
         "form, noise-free, with `render.estimator` \"ratio\" on quad lights), and the matte `shadow_` = 1 − "
         "luminance(shadowed)/luminance(unshadowed) of the pixel (0 where unshadowed is 0)",
         true, true},
        {Aov::Position, "P", {"P.X", "P.Y", "P.Z"}, ChannelType::Float, PartsMerge::Refused,
         "world-space position of the nearest sample's hit (the sample `Z` is from); 0 where nothing was hit", false,
         true},
        {Aov::MaterialId, "material_id", {"material_id.Y"}, ChannelType::Float, PartsMerge::Refused,
         "index of the nearest hit's material in `materials` (file order; the default grey matte after them), -1 "
         "where nothing or a light was hit",
         false, true},
        {Aov::CryptoMaterial, "crypto_material",
         {"CryptoMaterial00.R", "CryptoMaterial00.G", "CryptoMaterial00.B", "CryptoMaterial00.A", "CryptoMaterial01.R",
          "CryptoMaterial01.G", "CryptoMaterial01.B", "CryptoMaterial01.A", "CryptoMaterial02.R", "CryptoMaterial02.G",
          "CryptoMaterial02.B", "CryptoMaterial02.A"},
         ChannelType::Float, PartsMerge::RankedCoverage,
         "Cryptomatte of the material names (specification 1.2.0): the six materials of largest coverage of the "
         "pixel's camera samples, ranked, as (id, coverage) pairs; manifest in the header",
         false, true},
        {Aov::ObjectId, "object_id", {"object_id.Y"}, ChannelType::Float, PartsMerge::Refused,
         "index of the nearest hit's object (file order, a set's rows and an instance's objects consecutive: "
         "scenes/README.md, \"Object names\"), -1 where nothing or a light was hit",
         false, true},
        {Aov::CryptoObject, "crypto_object",
         {"CryptoObject00.R", "CryptoObject00.G", "CryptoObject00.B", "CryptoObject00.A", "CryptoObject01.R",
          "CryptoObject01.G", "CryptoObject01.B", "CryptoObject01.A", "CryptoObject02.R", "CryptoObject02.G",
          "CryptoObject02.B", "CryptoObject02.A"},
         ChannelType::Float, PartsMerge::RankedCoverage,
         "Cryptomatte of the object names (`name`; instanced objects `<instance>/<object>`), as `crypto_material`",
         false, true},
    };
    return table;
}

// The words the manual's AOV table uses for a PartsMerge.
inline const char* partsMergeName(PartsMerge m) {
    switch (m) {
        case PartsMerge::Mean: return "mean";
        case PartsMerge::Minimum: return "minimum";
        case PartsMerge::Sum: return "sum";
        case PartsMerge::Direction: return "hit-weighted mean, normalised";
        case PartsMerge::StandardError: return "pooled";
        case PartsMerge::RankedCoverage: return "coverage per id summed, re-ranked";
        case PartsMerge::Refused: return "refused (tiles only)";
    }
    return "";
}

// Channel c of `info` for the light group named `group` (ignored by an AOV not per group).
inline std::string aovChannelName(const AovInfo& info, size_t c, const std::string& group) {
    std::string name = info.channels[c];
    if (info.perLightGroup) name.replace(name.find("{}"), 2, group);
    return name;
}

inline const AovInfo& aovInfo(Aov aov) {
    for (const AovInfo& a : aovTable())
        if (a.aov == aov) return a;
    CHECK(false && "an Aov missing from aovTable()");
    return aovTable().front();
}

// The AOV an EXR channel belongs to (a per-group channel matched around its "{}"), or null for
// the beauty's R, G, B, A and unknown names.
inline const AovInfo* aovOfChannel(const std::string& channel) {
    for (const AovInfo& a : aovTable())
        for (const char* c : a.channels) {
            const std::string pattern = c;
            const size_t hole = a.perLightGroup ? pattern.find("{}") : std::string::npos;
            if (hole == std::string::npos ? channel == pattern
                                          : channel.size() > pattern.size() - 2 &&
                                                channel.compare(0, hole, pattern, 0, hole) == 0 &&
                                                channel.compare(channel.size() - (pattern.size() - hole - 2),
                                                                std::string::npos, pattern, hole + 2) == 0)
                return &a;
        }
    return nullptr;
}

inline std::vector<std::string> aovNames() {
    std::vector<std::string> names;
    for (const AovInfo& a : aovTable()) names.push_back(a.name);
    return names;
}

}  // namespace penumbra
