// Checkpoints: what an interrupted render has done, so that `--resume` continues it and ends
// with the image an uninterrupted render makes, bit for bit. A checkpoint holds a fingerprint
// of the render (named parts, each a 64-bit hash the caller makes: the scene file, the
// scene-changing flags, the geometry, Penumbra's version), the film's size, data window, tile
// size, AOVs and compositing-layer floats per pixel, which tiles are done with their ray counts,
// and every channel of the done tiles' pixels as the film holds them, compositing layers included
// (32-bit floats, so nothing is rounded). It is read only when all of that matches the render
// about to start; otherwise the Error says what differs. File layout (little-endian;
// scenes/README.md, "Interrupted renders"): the magic "PNMBCKP2" (1 was the layout before the
// compositing layers), then the fields in the order writeCheckpoint writes them, then a hash of
// all the bytes before it, so a damaged or truncated file is refused, never half-read.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "image/film.h"
#include "integrator/tile_grid.h"
#include "integrator/tile_scheduler.h"

namespace penumbra {

class OutputStage;

// Named parts, each a hash; a checkpoint resumes only under the same parts, in the same order.
using RenderFingerprint = std::vector<std::pair<std::string, uint64_t>>;

// The conventional place: beside the EXR, "out.exr" → "out.exr.checkpoint".
std::string checkpointPathFor(const std::string& exrPath);
// Where an interrupted render's partial image goes, so that it never replaces an existing
// (complete) output: "out.exr" → "out.partial.exr".
std::string partialPathFor(const std::string& exrPath);

// Writes atomically (image/atomic_file.h), or only stages it in `stage`; throws Error naming
// `path` on failure.
void writeCheckpoint(const std::string& path, const RenderFingerprint& fingerprint, const Film& film,
                     const TileGrid& grid, const TileLog& log, OutputStage* stage = nullptr);

// Reads `path` for a render of `film` (empty, of the size, window and AOVs it will have) over
// `grid` under `fingerprint`: restores the done tiles' pixels into the film and returns a log
// with those tiles done (and their ray counts). Throws Error naming `path` and what differs
// when the checkpoint is missing, damaged, or of another render.
TileLog readCheckpoint(const std::string& path, const RenderFingerprint& fingerprint, Film& film, const TileGrid& grid);

}  // namespace penumbra
