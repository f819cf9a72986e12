// "cone": {"base", "top", "base_radius", "top_radius", "caps" (default true), "material"}; a
// frustum (top_radius 0: a pointed cone; equal radii: a cylinder), analytic Embree user
// geometry (geometry/cone.h).
#include "geometry/cone.h"
#include "scene/registry.h"

namespace penumbra {

void parseConeObject(JsonObject& object, SceneBuilder& builder) {
    const Axis axis = parseAxis(object);
    const float baseRadius = float(object.required("base_radius").nonNegativeNumber());
    const JsonValue topRadiusKey = object.required("top_radius");
    const float topRadius = float(topRadiusKey.nonNegativeNumber());
    if (baseRadius == 0 && topRadius == 0) topRadiusKey.fail("base_radius and top_radius cannot both be 0");
    const auto caps = object.optional("caps");
    checkShape(object, validateCone(axis.base, axis.top, baseRadius, topRadius));
    builder.shapes<Cone>().add(Cone::make(axis.base, axis.top, baseRadius, topRadius, caps ? caps->boolean() : true),
                              builder.material(object));
}

}  // namespace penumbra
