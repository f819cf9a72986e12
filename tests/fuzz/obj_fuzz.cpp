// Fuzz target: bytes as an OBJ file through the strict OBJ reader (parseObj).
// Any input must give a mesh or a penumbra::Error.
#include <string_view>

#include "core/error.h"
#include "fuzz_target.h"
#include "scene/obj_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        (void)penumbra::parseObj(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.obj");
    } catch (const penumbra::Error&) {
    }
    return 0;
}
