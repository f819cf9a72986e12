// The checks a scene's outputs pass before it renders, so that no render is spent on outputs
// that would destroy something or could not be what the user asked for: the EXR is named .exr
// (an OpenEXR file under another extension would be misread; a PNG or JPEG is the preview's
// job); no output is a folder; no two outputs of the run are one file (the EXR, the preview,
// the checkpoint and partial image of an interruption, --stats=FILE, --trace, and the outputs of the scenes rendered before in the
// same batch); and no output is one of the scene's inputs (the scene file, its meshes and .npy
// sets). Paths are compared as files: the same file under two names is the same.
#pragma once

#include <string>
#include <vector>

#include "app/options.h"
#include "scene/loader.h"

namespace penumbra {

// Whether two paths name one file (the canonical path of what exists of each).
bool sameFile(const std::string& a, const std::string& b);

// Throws penumbra::Error naming the offending outputs. `claimed` holds the batch's outputs so
// far (with the scene that wrote each); this scene's are appended on success.
void checkOutputs(const LoadedScene& scene, const std::string& scenePath, const std::string& checkpointPath,
                  const std::string& partialPath, const Options& options, std::vector<std::string>& claimed);

}  // namespace penumbra
