// "whitted": the seed's coefficient material — {"diffuse": kd (default 0.5, may be textured),
// "specular": ks (0), "exponent": e (8), "reflection": kr (0), "transmission": kt (0),
// "ior": (1.5)}; all coefficients colours in [0,1]; every parameter may be textured.
#include "materials/whitted.h"
#include "scene/registry.h"

namespace penumbra {

std::unique_ptr<Material> parseWhittedMaterial(JsonObject& object) {
    WhittedCoefficients c;
    c.kd = parseTexturedColor(object, "diffuse", Color(0.5f), 1.0f);
    c.ks = parseTexturedColor(object, "specular", Color(0.0f), 1.0f);
    c.kr = parseTexturedColor(object, "reflection", Color(0.0f), 1.0f);
    c.kt = parseTexturedColor(object, "transmission", Color(0.0f), 1.0f);
    c.exponent = parseTexturedScalar(object, "exponent", 8.0f, 1e-3, 1e6);
    c.ior = parseTexturedScalar(object, "ior", 1.5f, 1e-3, 100);
    return std::make_unique<WhittedMaterial>(std::move(c));
}

}  // namespace penumbra
