// "mirror": {"color": reflectance in [0,1], default 0.9}; no Fresnel.
#include "materials/mirror.h"
#include "scene/registry.h"

namespace penumbra {

std::unique_ptr<Material> parseMirrorMaterial(JsonObject& object) {
    const auto color = object.optional("color");
    return std::make_unique<MirrorMaterial>(color ? color->color(1.0f) : Color(0.9f));
}

}  // namespace penumbra
