// "cone": a frustum, analytic Embree user geometry (geometry/cone.h).
#include "geometry/cone.h"
#include "scene/registry.h"

namespace penumbra {

const TypeSpec kConeSpec{
    "object", "cone", "analytic cone frustum",
    join({axisParams(),
          {Param::number("base_radius").atLeast(0).required().means("radius at `base`"),
           Param::number("top_radius").atLeast(0).required().means("radius at `top`"),
           Param::boolean("caps").byDefault(true).means("close the frustum with disks (no disk at a point)"),
           materialParam(), objectNameParam()}}),
    "One radius may be 0 (a pointed cone), not both; equal radii are a cylinder, computed exactly."};

void parseConeObject(Params& object, SceneBuilder& builder) {
    const Axis axis = parseAxis(object);
    const float baseRadius = object.number("base_radius"), topRadius = object.number("top_radius");
    if (baseRadius == 0 && topRadius == 0)
        object.value("top_radius")->fail("base_radius and top_radius cannot both be 0");
    const bool caps = object.boolean("caps");
    checkShape(object, validateCone(axis.base, axis.top, baseRadius, topRadius));
    builder.shapes<Cone>().add({axis.base, axis.top, baseRadius, topRadius, caps}, builder.material(object),
                                 builder.object(object));
}

}  // namespace penumbra
