// 8-bit display-referred previews (PNG or JPEG) of a Film's beauty, for looking at, not for
// compositing: the scene-linear RGB goes through an OpenColorIO display/view transform, is
// clipped to [0,1] and quantised to 0..255 (round to nearest). Only the data window is
// written (a crop preview is crop-sized).
// Alpha: PNG keeps the film's alpha, quantised the same way; JPEG has none. RGB is not divided
// by alpha: the file is read as straight (un-premultiplied) alpha, as PNG defines.
#pragma once

#include <string>

#include "image/film.h"

namespace penumbra {

struct PreviewOptions {
    std::string ocioConfigPath;  // empty: $OCIO if set, else the builtin config
    std::string display = "sRGB";
    std::string view = "Standard";
};

// Format by extension: .png, .jpg or .jpeg (any case). Writes atomically (temp file + rename),
// creating missing parent folders. Throws penumbra::Error on an unreadable config, an unknown
// display or view (the message lists those available), or any I/O failure.
void writePreview(const std::string& path, const Film& film, const PreviewOptions& opts);

}  // namespace penumbra
