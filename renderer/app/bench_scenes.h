// The benchmark's scenes (`penumbra bench`), compiled into the binary from scenes/ so every
// machine renders exactly the same ones: shadow-heavy (scenes/cones.json), specular
// (scenes/specular.json) and large (scenes/large.json). They load no mesh files.
#pragma once

#include <vector>

namespace penumbra {

struct BenchScene {
    const char* file;  // as in the source tree, e.g. "scenes/cones.json"
    const char* kind;  // "shadows", "specular", "large"
    const char* text;  // the JSON
};

const std::vector<BenchScene>& benchScenes();

}  // namespace penumbra
