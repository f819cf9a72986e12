// "glass": a smooth dielectric (materials/glass.h).
#include "materials/glass.h"
#include "scene/registry.h"

namespace penumbra {

const TypeSpec kGlassSpec{
    "material", "glass", "smooth dielectric: exact Fresnel reflection and refraction, total internal reflection",
    {Param::texturedScalar("ior").within(1e-3, 100).byDefault(1.5).means("index of refraction (outside is vacuum, 1)"),
     Param::color("absorption").within(0, 1).byDefault(1).means(
         "Beer–Lambert: the fraction transmitted through one unit of length at density 1"),
     Param::number("density").atLeast(0).byDefault(1).means(
         "scales the absorption coefficient: a path of length d transmits absorption^(density·d)"),
     bumpParam()},
    "Inside and outside come from the surface's orientation: triangle winding (counter-clockwise seen from "
    "outside), a quad's `edge_u × edge_v`, the analytic shapes' outward normals. Nested or touching dielectrics "
    "are not modelled: every glass surface is an interface with vacuum."};

std::unique_ptr<Material> parseGlassMaterial(Params& object) {
    TexturedScalar ior = parseTexturedScalar(object, "ior");
    const Color absorption = object.color("absorption");
    const float density = object.number("density");
    return std::make_unique<GlassMaterial>(std::move(ior), absorption, density);
}

}  // namespace penumbra
