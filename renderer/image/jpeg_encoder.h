// JPEG encoding of 8-bit RGB pixels through libjpeg(-turbo), in memory. Internal to the image
// module (the preview writer uses it). The settings are libjpeg's defaults, which are also what
// OpenImageIO used for previews before: baseline JFIF, 4:2:0 chroma subsampling, the accurate
// integer DCT, the standard quantisation tables scaled to `quality` (1..100).
#pragma once

#include <cstdint>
#include <vector>

namespace penumbra {

// `rgb`: width × height pixels, row-major, top row first, R,G,B bytes, no row padding.
// Throws std::runtime_error with libjpeg's reason.
std::vector<uint8_t> encodeJpeg(int width, int height, const uint8_t* rgb, int quality);

}  // namespace penumbra
