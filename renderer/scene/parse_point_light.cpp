// "point" light: an isotropic point emitter (lights/point_light.h).
#include "lights/point_light.h"
#include "scene/registry.h"

namespace penumbra {

const TypeSpec kPointLightSpec{"light", "point", "isotropic point light, hard shadows",
                               {Param::vector("position").required().means("position"),
                                Param::color("intensity").required().means("intensity I, W·sr⁻¹"),
                                lightGroupParam()}};

void parsePointLight(Params& object, SceneBuilder& builder) {
    const Vec3 position = object.vector("position");
    const Color intensity = object.color("intensity");
    builder.addLight(object, "point", std::make_unique<PointLight>(position, intensity));
}

}  // namespace penumbra
