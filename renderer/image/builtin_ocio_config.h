// The OpenColorIO config shipped with Penumbra (renderer/image/penumbra.ocio), compiled into
// the binary so previews work from any folder and without $OCIO. The text is generated at
// configure time from the .ocio file; edit that file, not the generated source.
#pragma once

namespace penumbra {

// The config's full YAML text, NUL-terminated, static lifetime.
const char* builtinOcioConfig();

}  // namespace penumbra
