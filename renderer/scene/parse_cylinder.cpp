// "cylinder": analytic Embree user geometry (geometry/cylinder.h).
#include "geometry/cylinder.h"
#include "scene/registry.h"

namespace penumbra {

const TypeSpec kCylinderSpec{
    "object", "cylinder", "analytic cylinder (Embree user geometry; exact, no tessellation)",
    join({axisParams(),
          {Param::number("radius").positive().required().means("radius"),
           Param::boolean("caps").byDefault(true).means("close the solid with disks at both ends; false: an open tube"),
           materialParam(), objectNameParam()}})};

void parseCylinderObject(Params& object, SceneBuilder& builder) {
    const Axis axis = parseAxis(object);
    const float radius = object.number("radius");
    const bool caps = object.boolean("caps");
    checkShape(object, validateCylinder(axis.base, axis.top, radius));
    builder.shapes<Cylinder>().add({axis.base, axis.top, radius, caps}, builder.material(object), builder.object(object));
}

}  // namespace penumbra
