// "camera": the pinhole camera (camera/camera.h).
#include "scene/registry.h"
#include "scene/sections.h"

namespace penumbra {

const TypeSpec kCameraSpec{
    "section", "camera", "pinhole camera",
    {Param::vector("position").byDefault(Vec3(0, 1.5f, -6)).means("pinhole position"),
     Param::vector("look_at").byDefault(Vec3(0, 1, 0)).means("point at the image centre; must differ from `position`"),
     Param::vector("up").byDefault(Vec3(0, 1, 0)).means("up direction; not parallel to the view direction"),
     Param::number("vfov").between(0, 180).byDefault(40).means("vertical field of view, degrees")},
    "Camera space (EXR `worldToCamera`): x right, y up, looking along −z."};

void parseCamera(Params& camera, CameraDesc& c) {
    c.position = camera.vector("position");
    c.lookAt = camera.vector("look_at");
    c.up = camera.vector("up");
    c.vfovDegrees = camera.number("vfov");
    const Vec3 forward = c.lookAt - c.position;
    if (!(length(forward) > 0)) camera.fail("look_at must differ from position");
    if (!(length(cross(normalize(forward), c.up)) > 1e-6f)) {
        const std::optional<JsonValue> up = camera.value("up");
        if (up) up->fail("up must not be zero or parallel to the viewing direction");
        camera.fail("up must not be zero or parallel to the viewing direction");
    }
}

}  // namespace penumbra
