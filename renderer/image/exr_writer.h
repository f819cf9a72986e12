// Scene-linear OpenEXR output of a Film. Pixels are written as they are in the film: linear
// Rec.709 / D65 ("lin_rec709"), not premultiplied by alpha, no clamping. Channels:
//   R,G,B,A        half (default) or float (ExrOptions::beautyFormat)
//   Z              float, camera-space depth, +inf where nothing was hit       (Aov::Depth)
//   N.X,N.Y,N.Z    half, world-space shading normal                            (Aov::Normal)
//   albedo.R,G,B   half                                                        (Aov::Albedo)
//   samples.Y      float, shadow rays per camera sample                        (Aov::Samples)
// Display window = the full image (0,0)-(fullWidth,fullHeight); data window = the film's.
// Header: Software; penumbra:renderTime (float, seconds); penumbra:spp (int); penumbra:seed
// (decimal string: uint64 exact); penumbra:scene; penumbra:colorSpace = "lin_rec709";
// chromaticities (Rec.709/D65); worldToCamera and worldToNDC as M44f in Imath's row-vector
// convention, i.e. the transpose of our column-vector Mat4.
#pragma once

#include <string>

#include "image/film.h"

namespace penumbra {

// The compression names ExrOptions::compression accepts, comma-separated, for messages.
const char* exrCompressionNames();

// Writes atomically (temp file + rename), creating missing parent folders. Throws
// penumbra::Error naming `path` on an unknown compression or any I/O failure; `path` is then
// left as it was.
void writeExr(const std::string& path, const Film& film, const ImageMetadata& meta, const ExrOptions& options);

}  // namespace penumbra
