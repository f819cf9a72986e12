// "matte": {"color": albedo in [0,1], constant or textured, default 0.5}.
#include "materials/matte.h"
#include "scene/registry.h"

namespace penumbra {

std::unique_ptr<Material> parseMatteMaterial(JsonObject& object) {
    // Albedo above 1 would reflect more energy than arrives.
    return std::make_unique<MatteMaterial>(parseTexturedColor(object, "color", Color(0.5f), 1.0f));
}

}  // namespace penumbra
