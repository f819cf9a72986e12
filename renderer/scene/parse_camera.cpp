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
    // Camera rays start at the position.
    if (!(maxComponent(abs(c.position)) <= kLargestSceneCoordinate))
        camera.value("position")->fail("a coordinate is beyond ±1.8e18, the largest ray origin Embree handles");
    // In double, as the camera's frame is built (Transform::cameraFromWorld): in float the squared
    // length of a view direction 1e20 long overflows and one 1e-30 long underflows, and either
    // would be blamed on "up".
    const Vec3d forward = Vec3d(c.lookAt) - Vec3d(c.position);
    if (!(length(forward) > 0)) {
        const std::optional<JsonValue> lookAt = camera.value("look_at");
        if (lookAt) lookAt->fail("look_at must differ from position");
        camera.fail("look_at must differ from position");
    }
    if (!(length(cross(normalize(forward), Vec3d(c.up))) > 1e-6)) {
        const std::optional<JsonValue> up = camera.value("up");
        if (up) up->fail("up must not be zero or parallel to the viewing direction");
        camera.fail("up must not be zero or parallel to the viewing direction");
    }
}

}  // namespace penumbra
