// Camera rays through pixel centres against a hand computation, and the NDC matrix against
// the raster position of projected points.
#include <gtest/gtest.h>

#include <cmath>

#include "camera/camera.h"

namespace penumbra {
namespace {

TEST(Camera, CentrePixelLooksAtTarget) {
    // 2×2 film: the image centre is the corner shared by the four pixels, raster (1, 1).
    CameraDesc desc{{0, 1.5f, -6}, {0, 1, 0}, {0, 1, 0}, 40};
    PerspectiveCamera camera(desc, 2, 2);
    const Ray ray = camera.generateRay(1, 1);
    const Vec3 expected = normalize(Vec3(0, -0.5f, 6));
    EXPECT_NEAR(ray.d.x, expected.x, 1e-6);
    EXPECT_NEAR(ray.d.y, expected.y, 1e-6);
    EXPECT_NEAR(ray.d.z, expected.z, 1e-6);
    EXPECT_EQ(ray.o, desc.position);
}

TEST(Camera, PixelCentresByHand) {
    // Camera at the origin looking down +z, 90° vertical fov, 4×2 film (aspect 2):
    // tan(45°) = 1, so raster (px, py) maps to the direction (-(2px/4 - 1)·2, 1 - 2py/2, 1)
    // — x is mirrored because looking along +z with y up puts +x on the viewer's left.
    CameraDesc desc{{0, 0, 0}, {0, 0, 1}, {0, 1, 0}, 90};
    PerspectiveCamera camera(desc, 4, 2);
    for (int py = 0; py < 2; ++py)
        for (int px = 0; px < 4; ++px) {
            const float cx = px + 0.5f, cy = py + 0.5f;
            const Vec3 expected = normalize(Vec3(-(2 * cx / 4 - 1) * 2, 1 - 2 * cy / 2, 1));
            const Ray ray = camera.generateRay(cx, cy);
            EXPECT_NEAR(ray.d.x, expected.x, 1e-6) << px << "," << py;
            EXPECT_NEAR(ray.d.y, expected.y, 1e-6) << px << "," << py;
            EXPECT_NEAR(ray.d.z, expected.z, 1e-6) << px << "," << py;
        }
}

TEST(Camera, DepthIsDistanceAlongViewAxis) {
    CameraDesc desc{{1, 2, 3}, {1, 2, 10}, {0, 1, 0}, 50};
    PerspectiveCamera camera(desc, 8, 8);
    EXPECT_NEAR(camera.depth({1, 2, 8}), 5.0f, 1e-5);
    EXPECT_NEAR(camera.depth({4, -1, 8}), 5.0f, 1e-5);  // off-axis points keep the axial depth
}

TEST(Camera, NdcMatrixMatchesRaster) {
    CameraDesc desc{{0.5f, 1, -4}, {0, 0.5f, 1}, {0, 1, 0}, 35};
    const int w = 64, h = 48;
    PerspectiveCamera camera(desc, w, h);
    const Mat4 m = camera.ndcFromWorld();
    for (float px : {3.5f, 32.0f, 60.25f})
        for (float py : {1.0f, 24.0f, 47.5f}) {
            const Ray ray = camera.generateRay(px, py);
            const Vec3 p = ray.at(7.0f);
            const float in[4] = {p.x, p.y, p.z, 1};
            float out[4] = {0, 0, 0, 0};
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) out[i] += m.m[i][j] * in[j];
            EXPECT_NEAR(out[0] / out[3], px / w, 1e-5);
            EXPECT_NEAR(out[1] / out[3], py / h, 1e-5);
            EXPECT_NEAR(out[3], camera.depth(p), 1e-4);
        }
}

}  // namespace
}  // namespace penumbra
