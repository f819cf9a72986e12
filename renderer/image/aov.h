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

struct AovInfo {
    Aov aov;
    const char* name;
    std::vector<const char*> channels;
    ChannelType type;
    const char* meaning;
};

// Types: depth stays float (half's 11-bit mantissa is too coarse for depth compositing); counts
// can exceed half's exact-integer range (2048), so float; normals and albedo are half.
inline const std::vector<AovInfo>& aovTable() {
    static const std::vector<AovInfo> table = {
        {Aov::Depth, "depth", {"Z"}, ChannelType::Float,
         "camera-space depth (distance along the view axis) of the nearest sample's hit; +inf where nothing was hit"},
        {Aov::Normal, "normal", {"N.X", "N.Y", "N.Z"}, ChannelType::Half,
         "world-space shading normal, facing the camera, averaged over the pixel's hits and normalised"},
        {Aov::Albedo, "albedo", {"albedo.R", "albedo.G", "albedo.B"}, ChannelType::Half,
         "material albedo, box-filtered (lights count as 0)"},
        {Aov::Samples, "samples", {"samples.Y"}, ChannelType::Float,
         "shadow rays per camera sample, pixel average — where the adaptive sampler spent its rays"},
        {Aov::Spp, "spp", {"spp.Y"}, ChannelType::Float, "camera samples taken in the pixel (varies with `render.adaptive`)"},
        {Aov::Error, "error", {"error.Y"}, ChannelType::Float,
         "standard error of the pixel's luminance, from its samples' spread (the i.i.d. formula: an overestimate for "
         "stratified samples)"},
        {Aov::Cost, "cost", {"cost.Y"}, ChannelType::Float,
         "seconds the render thread spent on the pixel, timed per pixel (a heat map of where the time went; sums to "
         "the threads' busy time; not deterministic)"},
    };
    return table;
}

inline std::vector<std::string> aovNames() {
    std::vector<std::string> names;
    for (const AovInfo& a : aovTable()) names.push_back(a.name);
    return names;
}

}  // namespace penumbra
