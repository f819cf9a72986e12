// penumbra merge: puts the EXRs of one image's parts back together — tiles (film.tile,
// --tile), crops (--pixelbounds, --cropwindow) and spp-split parts (render.spp_split,
// --spp-split) — into one EXR, as if one process had rendered it.
//
// The parts must belong together: the same display window, penumbra:seed, penumbra:spp,
// penumbra:sceneHash, Software and channels (names and types), else the merge stops naming the
// file and what differs. Files holding the same samples (penumbra:sampleRange) form a part of
// the spp; the parts must cover [0, spp) exactly, and each part's data windows must cover the
// merged window exactly, without overlap: the window the tiles split (penumbra:tiledWindow)
// when they are tiles, else the bounding box of every file's data window. What is missing is
// reported (tile numbers and rows, or pixel counts, or sample ranges) and nothing is written.
//
// Pixels: with one part, every channel is copied, so the merge is bit-identical to the whole
// render (renders are per-pixel deterministic). With K parts, each channel combines as its row
// of image/aov.h says (beauty R, G, B, A: the mean), a part of m of the n samples weighing m/n;
// the mean equals the whole render's to float rounding — within (2n + K + 3)·2⁻²⁴ of the value
// for float channels; half channels are rounded to half in each part, so they agree within about
// one unit in the last place of a half. Cryptomatte layers re-rank (image/cryptomatte_merge.h).
// Header: the first file's attributes, with the merged data window, penumbra:sampleRange
// (0, spp), penumbra:renderTime the sum over the files, penumbra:mergedFrom the file count, and
// no penumbra:tile or penumbra:tiledWindow. Written atomically (image/atomic_file.h).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "image/film.h"

namespace penumbra {

struct MergeReport {
    size_t files = 0;
    size_t sppParts = 0;  // distinct sample ranges
    size_t channels = 0;
    int fullWidth = 0, fullHeight = 0;
    PixelBounds window;  // the merged data window
};

// `threads`: OpenEXR's threads for reading and writing (0: none besides the caller). Throws
// penumbra::Error (naming the file concerned) when the inputs do not belong together, are
// incomplete or cannot be read, or the output cannot be written; `output` is then untouched.
MergeReport mergeExrFiles(const std::vector<std::string>& inputs, const std::string& output, int threads);

}  // namespace penumbra
