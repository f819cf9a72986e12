// "matte": a Lambertian reflector (materials/matte.h).
#include "materials/matte.h"
#include "scene/registry.h"

namespace penumbra {

// An albedo above 1 would reflect more energy than arrives: colours are in [0, 1].
const TypeSpec kMatteSpec{"material", "matte", "Lambertian reflector",
                          {Param::texturedColor("color").byDefault(0.5).means("albedo ρ; BRDF ρ/π"), bumpParam()}};

std::unique_ptr<Material> parseMatteMaterial(Params& object) {
    return std::make_unique<MatteMaterial>(parseTexturedColor(object, "color"));
}

}  // namespace penumbra
