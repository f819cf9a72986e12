// "glass": {"ior": index of refraction > 0 (default 1.5), "absorption": colour transmitted
// through one unit of length at density 1 (default 1: clear), "density": ≥ 0 (default 1)}.
#include "materials/glass.h"
#include "scene/registry.h"

namespace penumbra {

std::unique_ptr<Material> parseGlassMaterial(JsonObject& object) {
    const auto iorKey = object.optional("ior");
    const float ior = iorKey ? float(iorKey->positiveNumber()) : 1.5f;
    const auto absorption = object.optional("absorption");
    const auto density = object.optional("density");
    return std::make_unique<GlassMaterial>(ior, absorption ? absorption->color(1.0f) : Color(1.0f),
                                           density ? float(density->nonNegativeNumber()) : 1.0f);
}

}  // namespace penumbra
