// What the EXR writer and the merge share (internal to the image module, which alone sees
// OpenEXR): the names of the penumbra: header attributes that say which part of which image a
// file holds, and writing a prepared header with float channel data.
//   penumbra:sceneHash    string, 16 hex digits: LoadedScene::sceneHash
//   penumbra:sampleRange  V2i (begin, end): the camera samples [begin, end) of penumbra:spp
//   penumbra:tile         V2i (index, count), only in a tile (film.tile)
//   penumbra:tiledWindow  Box2i, only in a tile: the window the tiles split (inclusive, as EXR boxes)
//   penumbra:mergedFrom   int, only in a merge: how many files it was made of
#pragma once

#include <Imath/ImathBox.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfPixelType.h>

#include <cstddef>
#include <string>
#include <vector>

#include "image/film.h"

namespace penumbra {

class OutputStage;

inline constexpr const char* kSceneHashAttribute = "penumbra:sceneHash";
inline constexpr const char* kSampleRangeAttribute = "penumbra:sampleRange";
inline constexpr const char* kTileAttribute = "penumbra:tile";
inline constexpr const char* kTiledWindowAttribute = "penumbra:tiledWindow";
inline constexpr const char* kMergedFromAttribute = "penumbra:mergedFrom";

// EXR boxes are inclusive: the window [x0, x1) × [y0, y1) is (x0, y0)-(x1-1, y1-1).
inline Imath::Box2i boxOf(const PixelBounds& w) {
    return Imath::Box2i(Imath::V2i(w.x0, w.y0), Imath::V2i(w.x1 - 1, w.y1 - 1));
}
inline PixelBounds boundsOf(const Imath::Box2i& b) { return {b.min.x, b.max.x + 1, b.min.y, b.max.y + 1}; }

// One channel to write: its name, its pixel type in the file and its values as floats over the
// header's data window, row-major, consecutive pixels `stride` floats apart.
struct ExrChannelSource {
    std::string name;
    Imf::PixelType fileType;
    const float* data;
    size_t stride;
};

// Writes `header` (whose channel list names exactly `channels`) and the pixels atomically
// (image/atomic_file.h); half channels are the floats rounded to nearest even. Throws
// penumbra::Error naming `path`.
void writeExrFile(const std::string& path, const Imf::Header& header, const std::vector<ExrChannelSource>& channels,
                  OutputStage* stage = nullptr);

}  // namespace penumbra
