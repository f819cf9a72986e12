// Fuzz target: a scene file's text through the whole loader (loadSceneFromText: the JSON reader,
// the parameter tables, every type's parser, meshes and .npy files it names, relative to
// scenes/). Any input must load or raise penumbra::Error; nothing else may escape, crash or hang.
#include <string_view>

#include "core/error.h"
#include "core/parallel.h"
#include "fuzz_target.h"
#include "scene/loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // Two threads, so the loader's second thread (elements handed over in batches) runs too.
    static const penumbra::ThreadLimit threads(2);
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        penumbra::loadSceneFromText(text, "fuzz.json", PENUMBRA_SOURCE_DIR "/scenes");
    } catch (const penumbra::Error&) {
    }
    return 0;
}
