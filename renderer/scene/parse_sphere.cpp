// "sphere": analytic Embree user geometry (geometry/sphere.h).
#include "geometry/sphere.h"
#include "scene/registry.h"

namespace penumbra {

const TypeSpec kSphereSpec{"object", "sphere", "analytic sphere",
                           {Param::vector("center").required().means("centre"),
                            Param::number("radius").positive().required().means("radius"), materialParam(),
                            objectNameParam()}};

void parseSphereObject(Params& object, SceneBuilder& builder) {
    const Vec3 centre = object.vector("center");
    const float radius = object.number("radius");
    checkShape(object, validateSphere(centre, radius));
    builder.shapes<Sphere>().add({centre, radius}, builder.material(object), builder.object(object));
}

}  // namespace penumbra
