// The shadow tests' set-up (tests/render/shadow_test.cpp, layers_test.cpp): a horizontal square
// occluder at height kOccluderH between a light at height kH and the floor y = 0. With the light
// and occluder parallel to the floor, every shadow region is an axis-aligned rectangle given by
// similar triangles: a floor point p receives the shadow of occluder point o from light point l
// when p = s·o − (s−1)·l with s = H/(H−h). For a quad light the union over l is the whole shadow
// (penumbra + umbra) and the intersection is the umbra. A top-down camera's pixel footprints are
// axis-aligned rectangles on the floor, so a pixel is classified exactly against each region.
#pragma once

#include <algorithm>
#include <vector>

#include "camera/camera.h"
#include "support/render_text.h"

namespace penumbra::shadow_setup {

// An axis-aligned rectangle of the floor (x and z, world units).
struct Rect {
    double x0, x1, z0, z1;
    bool contains(const Rect& r) const { return r.x0 >= x0 && r.x1 <= x1 && r.z0 >= z0 && r.z1 <= z1; }
    bool disjoint(const Rect& r) const { return r.x1 <= x0 || r.x0 >= x1 || r.z1 <= z0 || r.z0 >= z1; }
};

constexpr int kSize = 64;  // film width and height, pixels
constexpr double kH = 4, kOccluderH = 1, kS = kH / (kH - kOccluderH);
inline const Rect kOccluder{-0.9, -0.6, -0.3, 0.3};

// Pixel (x, y)'s footprint on the floor.
inline Rect footprint(const PerspectiveCamera& camera, int x, int y) {
    const Vec3d a = floorPoint(camera, x, y), b = floorPoint(camera, x + 1, y + 1);
    return {std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.z, b.z), std::max(a.z, b.z)};
}

// The quad light both tests use: 0.6 × 0.6 at height kH, its footprint and its corners (world).
inline const Rect kQuadLight{-3.3, -2.7, -0.3, 0.3};
inline const std::vector<Vec3d> kQuadLightCorners = {{-3.3, kH, -0.3}, {-2.7, kH, -0.3}, {-2.7, kH, 0.3}, {-3.3, kH, 0.3}};

// The whole shadow and the umbra of the occluder under a quad light spanning `light` at height kH.
struct QuadShadow {
    Rect whole, umbra;
};
inline QuadShadow quadShadow(const Rect& light) {
    return {{kS * kOccluder.x0 - (kS - 1) * light.x1, kS * kOccluder.x1 - (kS - 1) * light.x0,
             kS * kOccluder.z0 - (kS - 1) * light.z1, kS * kOccluder.z1 - (kS - 1) * light.z0},
            {kS * kOccluder.x0 - (kS - 1) * light.x0, kS * kOccluder.x1 - (kS - 1) * light.x1,
             kS * kOccluder.z0 - (kS - 1) * light.z0, kS * kOccluder.z1 - (kS - 1) * light.z1}};
}

}  // namespace penumbra::shadow_setup
