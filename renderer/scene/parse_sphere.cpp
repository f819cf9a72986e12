// "sphere": {"center", "radius", "material"}; analytic Embree user geometry (geometry/sphere.h).
#include "geometry/sphere.h"
#include "scene/registry.h"

namespace penumbra {

void parseSphereObject(JsonObject& object, SceneBuilder& builder) {
    const Vec3 centre = object.required("center").vec3();
    const float radius = float(object.required("radius").positiveNumber());
    checkShape(object, validateSphere(centre, radius));
    builder.shapes<Sphere>().add(Sphere::make(centre, radius), builder.material(object));
}

}  // namespace penumbra
