// "disk": a two-sided flat disk, analytic Embree user geometry (geometry/disk.h).
#include "geometry/disk.h"
#include "scene/registry.h"

namespace penumbra {

const TypeSpec kDiskSpec{"object", "disk", "analytic flat disk, seen from both sides",
                         {Param::vector("center").required().means("centre"),
                          Param::vector("normal").required().means("non-zero; its direction is the disk's \"outside\" for glass"),
                          Param::number("radius").positive().required().means("radius"), materialParam(),
                          objectNameParam()}};

void parseDiskObject(Params& object, SceneBuilder& builder) {
    const Vec3 centre = object.vector("center");
    const Vec3 normal = object.vector("normal");
    if (!(length(normal) > 0)) object.value("normal")->fail("the normal must not be zero");
    const float radius = object.number("radius");
    checkShape(object, validateDisk(centre, normal, radius));
    builder.shapes<Disk>().add({centre, normal, radius}, builder.material(object), builder.object(object));
}

}  // namespace penumbra
