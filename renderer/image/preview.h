// 8-bit display-referred previews (PNG or JPEG) of a Film's beauty, for looking at, not for
// compositing: the scene-linear RGB goes through an OpenColorIO display/view transform, is
// clipped to [0,1] and quantised to 0..255 (round to nearest). Only the data window is
// written (a crop preview is crop-sized).
// Previews are opaque RGB, as pbrt's: the film's colour is associated with its alpha (what a
// pixel's samples missed adds black), so it is the image composited over black. Coverage is
// in the EXR's A channel, which is what compositing uses.
#pragma once

#include <string>

#include "image/film.h"

namespace penumbra {

class OutputStage;

struct PreviewOptions {
    std::string ocioConfigPath;  // empty: $OCIO if set, else the builtin config
    std::string display = "sRGB";
    std::string view = "Standard";
};

// Format by extension: .png, .jpg or .jpeg (any case). Writes atomically (temp file + rename),
// creating missing parent folders; with `stage`, only stages it there (image/atomic_file.h). Throws penumbra::Error on an unreadable config, an unknown
// display or view (the message lists those available), or any I/O failure.
void writePreview(const std::string& path, const Film& film, const PreviewOptions& opts, OutputStage* stage = nullptr);

// The same checks writePreview makes before writing (extension, config, display, view), so a
// render can fail before it starts rather than after.
void checkPreview(const std::string& path, const PreviewOptions& opts);

}  // namespace penumbra
