// "noise" and "turbulence" patterns: fBm of 3D noise and its absolute-value sum
// (textures/noise_pattern.h), and the noise basis every noise-based pattern shares.
#include "scene/registry.h"
#include "textures/noise_pattern.h"

namespace penumbra {

std::vector<Param> noiseBasisParams() {
    return {Param::integer("seed").atLeast(0).byDefault(0).means("selects the noise (deterministic; no global state)"),
            Param::choice("interpolation", {"gradient", "cosine"})
                .byDefault("gradient")
                .means("gradient (Perlin) noise with quintic fade, or the seed's value noise with cosine interpolation"),
            Param::integer("octaves").within(1, Fbm::kMaxOctaves).byDefault(4).means("fBm octaves: each doubles the frequency …"),
            Param::number("persistence").within(0, 1).byDefault(0.5).means("… and multiplies the amplitude by this"),
            Param::number("frequency").positive().byDefault(1).means("lattice cells per texture unit of the first octave"),
            Param::number("amplitude").byDefault(1).means("the first octave's amplitude")};
}

const TypeSpec kNoiseSpec{"texture", "noise",
                          "fBm of 3D noise, Σ a·qⁱ·n(f·2ⁱ·p); signed, so as a colour (n + 1)/2 indexes the ramp",
                          noiseBasisParams()};
const TypeSpec kTurbulenceSpec{"texture", "turbulence", "Σ a·qⁱ·|n(f·2ⁱ·p)|, in [0, …]", noiseBasisParams()};

namespace {
ParsedPattern noisePattern(Params& texture, bool turbulence) {
    NoisePatternParams params;
    parseNoiseBasis(texture, params);
    params.turbulence = turbulence;
    checkShape(texture, validateNoisePattern(params));
    return {std::make_unique<NoisePattern>(params), !turbulence};
}
}  // namespace

ParsedPattern parseNoisePattern(Params& texture) { return noisePattern(texture, false); }
ParsedPattern parseTurbulencePattern(Params& texture) { return noisePattern(texture, true); }

}  // namespace penumbra
