// "whitted": the seed's coefficient material (materials/whitted.h).
#include "materials/whitted.h"
#include "scene/registry.h"

namespace penumbra {

const TypeSpec kWhittedSpec{
    "material", "whitted",
    "the seed's coefficient material, L = kd·diffuse + ks·highlight + kr·L(reflected) + kt·L(refracted), with "
    "constant coefficients (no Fresnel; use `glass` for physical glass)",
    {Param::texturedColor("diffuse").byDefault(0.5).means("kd"),
     Param::texturedColor("specular").byDefault(0).means("ks of the Phong highlight (the same lobe as `plastic`'s)"),
     Param::texturedScalar("exponent").within(1e-3, 1e6).byDefault(8).means("highlight exponent"),
     Param::texturedColor("reflection").byDefault(0).means("kr, mirror reflection weight"),
     Param::texturedColor("transmission").byDefault(0).means("kt, refraction weight (lost under total internal reflection)"),
     Param::texturedScalar("ior").within(1e-3, 100).byDefault(1.5).means("index of refraction for the transmission"),
     bumpParam()}};

std::unique_ptr<Material> parseWhittedMaterial(Params& object) {
    WhittedCoefficients c;
    c.kd = parseTexturedColor(object, "diffuse");
    c.ks = parseTexturedColor(object, "specular");
    c.kr = parseTexturedColor(object, "reflection");
    c.kt = parseTexturedColor(object, "transmission");
    c.exponent = parseTexturedScalar(object, "exponent");
    c.ior = parseTexturedScalar(object, "ior");
    return std::make_unique<WhittedMaterial>(std::move(c));
}

}  // namespace penumbra
