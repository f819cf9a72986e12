// "mirror": perfect specular reflection without Fresnel (materials/mirror.h).
#include "materials/mirror.h"
#include "scene/registry.h"

namespace penumbra {

const TypeSpec kMirrorSpec{"material", "mirror", "perfect specular reflector, no Fresnel (the same at every angle)",
                           {Param::texturedColor("color").byDefault(0.9).means("reflectance"), bumpParam()}};

std::unique_ptr<Material> parseMirrorMaterial(Params& object) {
    return std::make_unique<MirrorMaterial>(parseTexturedColor(object, "color"));
}

}  // namespace penumbra
