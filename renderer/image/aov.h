// The AOVs (arbitrary output variables) a render can write beside the beauty: each one's name in
// scene files and on the command line (`output.aovs`, `--aovs`), its EXR channels, their pixel
// type and what they hold. The one list behind the parser, the EXR writer's channel names,
// `penumbra --describe aovs` and the AOV table of scenes/README.md.
#pragma once

#include <string>
#include <vector>

#include "image/film.h"

namespace penumbra {

enum class ChannelType { Half, Float };

// How penumbra merge combines the parts of an spp split (render.spp_split), a part of m of the n
// samples weighing m/n: the mean of the parts (what the whole render's average over samples is),
// their minimum, their sum, the sum of the parts' direction sums normalised (a part of a split
// writes the mean of its hits' normals, not normalised; its hits are A × m), or the standard
// error of the pooled samples (from each part's mean luminance and standard error).
enum class PartsMerge { Mean, Minimum, Sum, Direction, StandardError };

struct AovInfo {
    Aov aov;
    const char* name;
    std::vector<const char*> channels;
    ChannelType type;
    PartsMerge partsMerge;
    const char* meaning;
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
    }
    return "";
}

inline std::vector<std::string> aovNames() {
    std::vector<std::string> names;
    for (const AovInfo& a : aovTable()) names.push_back(a.name);
    return names;
}

}  // namespace penumbra
