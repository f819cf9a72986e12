// "glass": {"ior": index of refraction in [0.001, 100] (default 1.5, may be textured), "absorption": colour transmitted
// through one unit of length at density 1 (default 1: clear), "density": ≥ 0 (default 1)}.
#include "materials/glass.h"
#include "scene/registry.h"

namespace penumbra {

std::unique_ptr<Material> parseGlassMaterial(JsonObject& object) {
    TexturedScalar ior = parseTexturedScalar(object, "ior", 1.5f, 1e-3, 100);
    const auto absorption = object.optional("absorption");
    const auto density = object.optional("density");
    return std::make_unique<GlassMaterial>(std::move(ior), absorption ? absorption->color(1.0f) : Color(1.0f),
                                           density ? float(density->nonNegativeNumber()) : 1.0f);
}

}  // namespace penumbra
