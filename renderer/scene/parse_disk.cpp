// "disk": {"center", "normal", "radius", "material"}; a two-sided flat disk, analytic Embree
// user geometry (geometry/disk.h).
#include "geometry/disk.h"
#include "scene/registry.h"

namespace penumbra {

void parseDiskObject(JsonObject& object, SceneBuilder& builder) {
    const Vec3 centre = object.required("center").vec3();
    const JsonValue normalKey = object.required("normal");
    const Vec3 normal = normalKey.vec3();
    if (!(length(normal) > 0)) normalKey.fail("the normal must not be zero");
    const float radius = float(object.required("radius").positiveNumber());
    checkShape(object, validateDisk(centre, normal, radius));
    builder.shapes<Disk>().add(Disk::make(centre, normal, radius), builder.material(object));
}

}  // namespace penumbra
