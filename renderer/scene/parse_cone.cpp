// "cone": {"base", "top", "base_radius", "top_radius", "caps" (default true), "material"}; a
// frustum (top_radius 0: a pointed cone; equal radii: a cylinder), analytic Embree user
// geometry (geometry/cone.h).
#include "scene/registry.h"

namespace penumbra {

void parseConeObject(JsonObject& object, SceneBuilder& builder) {
    const Vec3 base = object.required("base").vec3();
    const JsonValue topKey = object.required("top");
    const Vec3 top = topKey.vec3();
    if (base == top) topKey.fail("top must differ from base (the axis would have no direction)");
    const float baseRadius = float(object.required("base_radius").nonNegativeNumber());
    const JsonValue topRadiusKey = object.required("top_radius");
    const float topRadius = float(topRadiusKey.nonNegativeNumber());
    if (baseRadius == 0 && topRadius == 0) topRadiusKey.fail("base_radius and top_radius cannot both be 0");
    const auto caps = object.optional("caps");
    checkShape(object, validateCone(base, top, baseRadius, topRadius));
    builder.scene().cones.add(Cone::make(base, top, baseRadius, topRadius, caps ? caps->boolean() : true),
                              builder.material(object));
}

}  // namespace penumbra
