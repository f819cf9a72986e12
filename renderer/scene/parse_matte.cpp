// "matte": {"color": albedo [r,g,b] or grey number in [0,1], default 0.5}.
#include "materials/matte.h"
#include "scene/registry.h"

namespace penumbra {

std::unique_ptr<Material> parseMatteMaterial(JsonObject& object) {
    const std::optional<JsonValue> color = object.optional("color");
    // Albedo above 1 would reflect more energy than arrives.
    return std::make_unique<MatteMaterial>(color ? color->color(1.0f) : Color(0.5f));
}

}  // namespace penumbra
