// "cylinder": {"base", "top", "radius", "caps" (default true), "material"}; analytic
// Embree user geometry (geometry/cylinder.h).
#include "scene/registry.h"

namespace penumbra {

void parseCylinderObject(JsonObject& object, SceneBuilder& builder) {
    const Vec3 base = object.required("base").vec3();
    const JsonValue topKey = object.required("top");
    const Vec3 top = topKey.vec3();
    if (base == top) topKey.fail("top must differ from base (the axis would have no direction)");
    const float radius = float(object.required("radius").positiveNumber());
    const auto caps = object.optional("caps");
    checkShape(object, validateCylinder(base, top, radius));
    builder.scene().cylinders.add(Cylinder::make(base, top, radius, caps ? caps->boolean() : true), builder.material(object));
}

}  // namespace penumbra
