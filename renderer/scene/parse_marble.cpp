// "marble" pattern: the seed's construction (textures/marble_pattern.h).
#include "scene/registry.h"
#include "textures/marble_pattern.h"

namespace penumbra {

const TypeSpec kMarbleSpec{
    "texture", "marble",
    "the seed's construction — two noise values r, r₂ (one at an offset point), x′ = x + T·sin 2π(x + r), "
    "y′ = y + T·sin 2π(y + r₂), value = triangle wave of |p′| in [0, 1]",
    join({noiseBasisParams(),
          {Param::number("turbulence").atLeast(0).byDefault(0.25).means("T: how far noise bends the shells")}})};

ParsedPattern parseMarblePattern(Params& texture) {
    MarbleParams params;
    parseNoiseBasis(texture, params);
    params.turbulence = texture.number("turbulence");
    checkShape(texture, validateMarble(params));
    return {std::make_unique<MarblePattern>(params), false};
}

}  // namespace penumbra
