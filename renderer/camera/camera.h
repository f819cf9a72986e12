// PerspectiveCamera: a pinhole at `position` looking at `lookAt`, vertical field of view
// `vfovDegrees`, film of width × height pixels. Raster space has (0,0) at the top-left corner
// of the image and pixel (x, y) covers [x, x+1) × [y, y+1); the ray through raster point
// (px, py) has a unit direction and starts at the pinhole. Camera space: x right, y up,
// looking along -z.
#pragma once

#include "geometry/ray.h"
#include "math/transform.h"

namespace penumbra {

struct CameraDesc {
    Vec3 position{0, 1.5f, -6};
    Vec3 lookAt{0, 1, 0};
    Vec3 up{0, 1, 0};
    float vfovDegrees = 40;
};

class PerspectiveCamera {
  public:
    PerspectiveCamera(const CameraDesc& desc, int width, int height);

    // Inline: one per camera sample, where the call and the returned Ray's copy cost a sixth of it.
    Ray generateRay(float px, float py) const {
        const float xc = (2.0f * px / width_ - 1.0f) * tanHalfFov_ * aspect_;
        const float yc = (1.0f - 2.0f * py / height_) * tanHalfFov_;
        Ray ray;
        ray.o = position_;
        ray.d = normalize(worldFromCamera_.vector(Vec3(xc, yc, -1.0f)));
        return ray;
    }
    // Distance along the viewing axis (the EXR `Z` channel) of a world point: −z in camera space.
    // The map is affine (last row 0, 0, 0, 1; checked at construction), so Transform::point's w is
    // 1 for every finite point and its z row alone gives the same bits.
    float depth(const Vec3& pWorld) const {
        const auto& a = cameraFromWorld_.matrix().m;
        return -(a[2][0] * pWorld.x + a[2][1] * pWorld.y + a[2][2] * pWorld.z + a[2][3]);
    }

    const Transform& cameraFromWorld() const { return cameraFromWorld_; }
    // Projective map to NDC: x, y in [0,1] across the full image, (0,0) top-left, z = 1/depth.
    Mat4 ndcFromWorld() const;

  private:
    Transform cameraFromWorld_;
    Transform worldFromCamera_;
    Vec3 position_;
    float width_, height_;
    float tanHalfFov_, aspect_;
};

}  // namespace penumbra
