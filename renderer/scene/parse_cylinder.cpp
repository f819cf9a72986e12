// "cylinder": {"base", "top", "radius", "caps" (default true), "material"}; analytic
// Embree user geometry (geometry/cylinder.h).
#include "geometry/cylinder.h"
#include "scene/registry.h"

namespace penumbra {

void parseCylinderObject(JsonObject& object, SceneBuilder& builder) {
    const Axis axis = parseAxis(object);
    const float radius = float(object.required("radius").positiveNumber());
    const auto caps = object.optional("caps");
    checkShape(object, validateCylinder(axis.base, axis.top, radius));
    builder.shapes<Cylinder>().add(Cylinder::make(axis.base, axis.top, radius, caps ? caps->boolean() : true),
                                  builder.material(object));
}

}  // namespace penumbra
