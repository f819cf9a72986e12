// "plastic": {"color": kd (default 0.5, may be textured), "specular": ks (default 0.04, may be textured),
// "exponent": Phong exponent e in [0.001, 1e6] (default 16, may be textured)};
// kd + ks ≤ 1 per channel.
#include "materials/plastic.h"
#include "scene/registry.h"

namespace penumbra {

std::unique_ptr<Material> parsePlasticMaterial(JsonObject& object) {
    TexturedColor kd = parseTexturedColor(object, "color", Color(0.5f), 1.0f);
    TexturedColor ks = parseTexturedColor(object, "specular", Color(0.04f), 1.0f);
    TexturedScalar exponent = parseTexturedScalar(object, "exponent", 16.0f, 1e-3, 1e6);
    if (kd.isConstant() && ks.isConstant())  // a texture's colours are checked against 1 alone
        for (int k = 0; k < 3; ++k)
            if (kd.constant()[k] + ks.constant()[k] > 1.0f)
                object.value().fail("color + specular must be <= 1 per channel (energy conservation)");
    return std::make_unique<PlasticMaterial>(std::move(kd), std::move(ks), std::move(exponent));
}

}  // namespace penumbra
