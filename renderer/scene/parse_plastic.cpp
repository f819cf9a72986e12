// "plastic": a matte base plus a Phong highlight (materials/plastic.h).
#include "materials/plastic.h"
#include "scene/registry.h"

namespace penumbra {

const TypeSpec kPlasticSpec{
    "material", "plastic", "matte base plus a glossy highlight lit by point and quad lights",
    {Param::texturedColor("color").byDefault(0.5).means("diffuse albedo kd"),
     Param::texturedColor("specular").byDefault(0.04).means("highlight reflectance ks; kd + ks ≤ 1 per channel"),
     Param::texturedScalar("exponent")
         .within(1e-3, 1e6)
         .byDefault(16)
         .means("Phong exponent e; the lobe is ks·(e + 2)/(2π)·cosᵉα, α the angle between the light direction and "
                "the viewer's mirror direction (energy-normalised modified Phong: shinier means smaller and brighter, "
                "not more energy; about a quarter of the Blinn–Phong exponent that gives the same highlight). Integer "
                "exponents up to 1024 get the ratio estimator's closed form for this lobe; others keep its plain "
                "estimate"),
     bumpParam()}};

std::unique_ptr<Material> parsePlasticMaterial(Params& object) {
    TexturedColor kd = parseTexturedColor(object, "color");
    TexturedColor ks = parseTexturedColor(object, "specular");
    TexturedScalar exponent = parseTexturedScalar(object, "exponent");
    if (kd.isConstant() && ks.isConstant())  // a texture's colours are checked against 1 alone
        for (int k = 0; k < 3; ++k)
            if (kd.constant()[k] + ks.constant()[k] > 1.0f)
                object.fail("color + specular must be <= 1 per channel (energy conservation)");
    return std::make_unique<PlasticMaterial>(std::move(kd), std::move(ks), std::move(exponent));
}

}  // namespace penumbra
