// "mirror": {"color": reflectance in [0,1], default 0.9, may be textured}; no Fresnel.
#include "materials/mirror.h"
#include "scene/registry.h"

namespace penumbra {

std::unique_ptr<Material> parseMirrorMaterial(JsonObject& object) {
    return std::make_unique<MirrorMaterial>(parseTexturedColor(object, "color", Color(0.9f), 1.0f));
}

}  // namespace penumbra
