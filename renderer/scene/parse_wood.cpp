// "wood" pattern: rings about the texture z axis bent by noise (textures/wood_pattern.h).
#include "scene/registry.h"
#include "textures/wood_pattern.h"

namespace penumbra {

const TypeSpec kWoodSpec{
    "texture", "wood", "rings about the texture z axis, value = fract(F·√(x² + y²) + T·fbm(p))",
    join({noiseBasisParams(),
          {Param::number("turbulence").atLeast(0).byDefault(0.25).means("T: how far noise shifts the rings"),
           Param::number("ring_frequency").positive().byDefault(4).means("F: rings per texture unit of radius")}})};

ParsedPattern parseWoodPattern(Params& texture) {
    WoodParams params;
    parseNoiseBasis(texture, params);
    params.turbulence = texture.number("turbulence");
    params.ringFrequency = texture.number("ring_frequency");
    checkShape(texture, validateWood(params));
    return {std::make_unique<WoodPattern>(params), false};
}

}  // namespace penumbra
