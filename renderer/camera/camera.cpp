#include "camera/camera.h"

#include <cmath>

#include "core/check.h"

namespace penumbra {

PerspectiveCamera::PerspectiveCamera(const CameraDesc& desc, int width, int height)
    : cameraFromWorld_(Transform::cameraFromWorld(desc.position, desc.lookAt, desc.up)),
      worldFromCamera_(cameraFromWorld_.inverse()),
      position_(desc.position),
      width_(float(width)),
      height_(float(height)),
      tanHalfFov_(float(std::tan(double(desc.vfovDegrees) * M_PI / 360.0))),
      aspect_(float(width) / float(height)) {
    const auto& lastRow = cameraFromWorld_.matrix().m[3];
    CHECK(lastRow[0] == 0 && lastRow[1] == 0 && lastRow[2] == 0 && lastRow[3] == 1);  // depth() relies on it
}

Mat4 PerspectiveCamera::ndcFromWorld() const {
    // With w = -z_c: x_ndc = (x_c / w / (tan·aspect) + 1) / 2, y_ndc = (1 - y_c / w / tan) / 2.
    Mat4 ndcFromCamera;
    ndcFromCamera.m[0][0] = 0.5f / (tanHalfFov_ * aspect_);
    ndcFromCamera.m[0][2] = -0.5f;
    ndcFromCamera.m[1][1] = -0.5f / tanHalfFov_;
    ndcFromCamera.m[1][2] = -0.5f;
    ndcFromCamera.m[2][3] = 1.0f;
    ndcFromCamera.m[3][2] = -1.0f;
    return ndcFromCamera * cameraFromWorld_.matrix();
}

}  // namespace penumbra
