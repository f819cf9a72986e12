// PNG encoding of 8-bit RGB pixels through libpng, in memory. Internal to the image module
// (the preview writer uses it). The bytes are those OpenImageIO wrote for previews before,
// less its all-zero oFFs chunk: 8 bits per channel, colour type RGB, not interlaced, libpng's
// adaptive row filters, zlib level 6 with the default strategy, and no colour chunk (gAMA,
// sRGB, iCCP): the pixels are in whatever display encoding the OCIO view chose, and the file
// makes no claim about it.
#pragma once

#include <cstdint>
#include <vector>

namespace penumbra {

// `rgb`: width × height pixels, row-major, top row first, R,G,B bytes, no row padding.
// Throws std::runtime_error with libpng's reason.
std::vector<uint8_t> encodePng(int width, int height, const uint8_t* rgb);

}  // namespace penumbra
