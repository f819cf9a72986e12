// Scene-linear OpenEXR output of a Film, through OpenEXR's C++ API (Imf::OutputFile: one
// part, scanlines, top row first). Pixels are written as they are in the film: linear
// Rec.709 / D65 ("lin_rec709"), not premultiplied by alpha, no clamping; half channels are the
// film's floats rounded to nearest even. Channels:
//   R,G,B,A        half (default) or float (ExrOptions::beautyFormat)
//   then each AOV the film holds, in the order, with the channel names and types, of
//   image/aov.h's table (Z; N.X,N.Y,N.Z; albedo.R,G,B; samples.Y; spp.Y; error.Y; the compositing
//   layers diffuse_direct.R,G,B …; a per-light-group AOV once per group of the film, in its order,
//   "{}" in its channel names replaced by the group's name: light_key.R).
// Display window = the full image [0,fullWidth) × [0,fullHeight); data window = the film's
// (EXR stores both as inclusive boxes, max = end - 1).
// Header: Software; penumbra:renderTime (float, seconds); penumbra:spp (int); penumbra:seed
// (decimal string: uint64 exact); penumbra:scene; penumbra:colorSpace = "lin_rec709";
// chromaticities (Rec.709/D65); worldToCamera and worldToNDC as M44f in Imath's row-vector
// convention, i.e. the transpose of our column-vector Mat4; capDate (local time, what
// OpenImageIO calls DateTime); pixelAspectRatio 1, screenWindowCenter (0,0), screenWindowWidth 1;
// for dwaa/dwab, dwaCompressionLevel (45, OpenEXR's default); which part of which image the file
// holds: penumbra:sceneHash, penumbra:sampleRange and, in a tile, penumbra:tile and
// penumbra:tiledWindow (image/exr_layout.h), what penumbra merge checks and assembles. When the
// metadata has tiles: penumbra:tileSize, penumbra:tilesTotal, penumbra:tilesDoneCount,
// penumbra:partial (int 0/1), and for a partial image penumbra:tilesDone (ranges),
// penumbra:progress (float, done/total); penumbra:interruptedBy (the signal) after an
// interruption (scenes/README.md). The files are byte for byte those OpenImageIO 2.4 wrote
// before, capDate and renderTime aside.
#pragma once

#include <string>
#include <vector>

#include "image/film.h"

namespace penumbra {

class OutputStage;

// The compression names ExrOptions::compression accepts, comma-separated, for messages, and as
// a list (the scene format's table of `output.compression`).
const char* exrCompressionNames();
std::vector<std::string> exrCompressions();

// Writes atomically (temp file + rename), creating missing parent folders; with `stage`, only
// stages the file there (image/atomic_file.h), to be committed with the scene's other outputs.
// Throws penumbra::Error naming `path` on an unknown compression or any I/O failure; `path` is
// then left as it was.
void writeExr(const std::string& path, const Film& film, const ImageMetadata& meta, const ExrOptions& options,
              OutputStage* stage = nullptr);

}  // namespace penumbra
