// "whitted": the seed's coefficient material — {"diffuse": kd (default 0.5, may be textured),
// "specular": ks (0), "exponent": e (32), "reflection": kr (0), "transmission": kt (0),
// "ior": (1.5)}; all coefficients colours in [0,1].
#include "materials/whitted.h"
#include "scene/registry.h"

namespace penumbra {

std::unique_ptr<Material> parseWhittedMaterial(JsonObject& object) {
    WhittedCoefficients c;
    c.kd = parseTexturedColor(object, "diffuse", Color(0.5f), 1.0f);
    auto color = [&](const char* key, Color& out) {
        if (const auto v = object.optional(key)) out = v->color(1.0f);
    };
    color("specular", c.ks);
    color("reflection", c.kr);
    color("transmission", c.kt);
    if (const auto e = object.optional("exponent")) c.exponent = float(e->positiveNumber());
    if (const auto ior = object.optional("ior")) c.ior = float(ior->positiveNumber());
    return std::make_unique<WhittedMaterial>(std::move(c));
}

}  // namespace penumbra
