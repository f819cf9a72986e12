// penumbra merge TILES... -o FULL.exr: puts the EXRs of one image's tiles and spp parts back
// together (image/exr_merge.h) and says what it made on stderr (unless --quiet).
#pragma once

#include "app/options.h"

namespace penumbra {

// Exit status: 0 written, 1 the files do not belong together, are incomplete or unreadable, or
// the output cannot be written (the message on stderr names the file and the reason).
int mergeCommand(const Options& options);

}  // namespace penumbra
