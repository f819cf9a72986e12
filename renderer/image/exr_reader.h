// Reading single-part flat EXR images (scanline or tiled) through OpenEXR, for penumbra merge.
// Internal to the image module: the header is OpenEXR's. Windows come back half-open, as
// PixelBounds ([x0, x1) × [y0, y1)), not as EXR's inclusive boxes.
#pragma once

#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfPixelType.h>

#include <string>
#include <vector>

#include "image/film.h"

namespace penumbra {

// One channel's pixels over the data window, row-major, top row first, as floats (half values
// convert exactly); `type` is its pixel type in the file.
struct ExrChannelPixels {
    std::string name;
    Imf::PixelType type;
    std::vector<float> values;
};

// The header only. Throws penumbra::Error naming `path` when the file cannot be opened, is not
// an EXR, or holds several parts or deep data.
Imf::Header readExrHeader(const std::string& path);

// Every channel's pixels, in the header's channel order (alphabetical, as EXR keeps them).
// Throws penumbra::Error naming `path` on the same grounds, or on a channel that is not half or
// float, or on truncated or corrupt pixel data.
std::vector<ExrChannelPixels> readExrPixels(const std::string& path);

}  // namespace penumbra
