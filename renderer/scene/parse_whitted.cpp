// "whitted": the seed's coefficient material — {"diffuse": kd (default 0.5, may be textured),
// "specular": ks (0), "exponent": e (32), "reflection": kr (0), "transmission": kt (0),
// "ior": (1.5)}; all coefficients colours in [0,1], each may be textured.
#include "materials/whitted.h"
#include "scene/registry.h"

namespace penumbra {

std::unique_ptr<Material> parseWhittedMaterial(JsonObject& object) {
    WhittedCoefficients c;
    c.kd = parseTexturedColor(object, "diffuse", Color(0.5f), 1.0f);
    c.ks = parseTexturedColor(object, "specular", Color(0.0f), 1.0f);
    c.kr = parseTexturedColor(object, "reflection", Color(0.0f), 1.0f);
    c.kt = parseTexturedColor(object, "transmission", Color(0.0f), 1.0f);
    if (const auto e = object.optional("exponent")) c.exponent = float(e->positiveNumber());
    if (const auto ior = object.optional("ior")) c.ior = float(ior->positiveNumber());
    return std::make_unique<WhittedMaterial>(std::move(c));
}

}  // namespace penumbra
