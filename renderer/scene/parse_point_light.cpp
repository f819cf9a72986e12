// "point" light: {"position", "intensity"}; intensity I in W·sr⁻¹ per channel.
#include "lights/point_light.h"
#include "scene/registry.h"

namespace penumbra {

void parsePointLight(JsonObject& object, SceneBuilder& builder) {
    const Vec3 position = object.required("position").vec3();
    const Color intensity = object.required("intensity").color();
    builder.scene().lights.push_back(std::make_unique<PointLight>(position, intensity));
}

}  // namespace penumbra
