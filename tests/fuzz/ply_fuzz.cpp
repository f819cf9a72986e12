// Fuzz target: bytes as a PLY file through the PLY reader (parsePly).
// Any input must give a mesh or a penumbra::Error.
#include <string_view>

#include "core/error.h"
#include "fuzz_target.h"
#include "scene/ply_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        (void)penumbra::parsePly(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.ply");
    } catch (const penumbra::Error&) {
    }
    return 0;
}
