// "checker" pattern: unit cells (textures/checker_pattern.h).
#include "scene/registry.h"
#include "textures/checker_pattern.h"

namespace penumbra {

const TypeSpec kCheckerSpec{"texture", "checker", "(⌊x⌋ + ⌊y⌋ + ⌊z⌋) mod 2, unit cells", {}};

ParsedPattern parseCheckerPattern(Params&) { return {std::make_unique<CheckerPattern>(), false}; }

}  // namespace penumbra
