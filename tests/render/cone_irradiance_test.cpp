// Issue 13's cone question: converged, pbrt-v3 renders an analytic cone's lit side up to 2× darker
// than Penumbra near its silhouette and apex. Which is right is settled here against the closed
// form, computed without the renderer's tracer: each pixel's camera rays (the camera alone) meet
// the pointed cone in the test's own double-precision solve; there a matte surface of albedo ρ
// shows ρ/π·E, E by Lambert's polygon formula clipped to the tangent plane (for a convex cone the
// clipping is its whole self-shadowing). The ratio estimator returns exactly that closed form times
// the fraction of light samples found unblocked, so a shadow ray that starts inside the cone and
// hits it (pbrt-v3's failure: its cone hit points' error bounds are too small, mmp/pbrt-v3#44)
// darkens a pixel by the blocked fraction — tens of per cent where pbrt-v3 goes wrong.
// The answer: Penumbra is right (its hits are rebuilt on the exact surface in double with bounded
// error, and shadow rays leave past that bound); the test keeps it so. Tolerance per fully covered
// pixel: 1e-3 relative, plus a quarter of the closed form's range over the pixel (16 camera
// samples, one in each cell of a 4×4 grid — the Sobol′ net is stratified so, as the jittered grid
// is — and the 8×8 midpoint rule each err by at most about one cell's range); the pixels where
// pbrt-v3 fails are off by 10–60 %. A pixel counts as covered when its four corners are on the
// cone: the cone's outline is convex, so then all of the pixel is (the midpoints alone missed
// slivers along the rim, where a camera sample can fall).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "math/polygon_moments.h"
#include "support/render_text.h"

namespace penumbra {
namespace {

constexpr int kWidth = 32, kHeight = 48;
const Vec3d kBase(-1.9, 0, 0.6), kAxis(0, 1, 0);
constexpr double kHeightCone = 1.9, kRadius = 0.7, kAlbedo = 0.8;

// The scene of issue 13's Whitted comparison, narrowed to its cone (no floor: misses are black).
const char* kConeScene = R"({
  "film": {"width": 32, "height": 48},
  "camera": {"position": [0, 2.2, -6.5], "look_at": [-1.9, 0.95, 0.6], "vfov": 17},
  "render": {"spp": 16, "estimator": "ratio"},
  "materials": {"red": {"type": "matte", "color": [0.8, 0.25, 0.2]}},
  "lights": [{"type": "quad", "corner": [-1.0, 4.5, -1.6], "edge_u": [2, 0, 0], "edge_v": [0, 0, 1.2], "radiance": 1}],
  "objects": [{"type": "cone", "base": [-1.9, 0, 0.6], "top": [-1.9, 1.9, 0.6], "base_radius": 0.7, "top_radius": 0,
               "caps": false, "material": "red"}]})";

// The nearest t > 0 where the ray meets the cone's side, with the outward unit normal there;
// false when it misses. Radius R·(1 − h/H) at height h above the base.
bool hitCone(const Vec3d& o, const Vec3d& d, Vec3d& p, Vec3d& n) {
    const double k = kRadius / kHeightCone;
    const Vec3d q = o - kBase;
    const double qz = dot(q, kAxis), dz = dot(d, kAxis);
    const Vec3d qr = q - kAxis * qz, dr = d - kAxis * dz;
    // |qr + t·dr|² = k²·(H − qz − t·dz)²
    const double h0 = kHeightCone - qz;
    const double a = dot(dr, dr) - k * k * dz * dz;
    const double b = 2 * (dot(dr, qr) + k * k * dz * h0);
    const double c = dot(qr, qr) - k * k * h0 * h0;
    const double disc = b * b - 4 * a * c;
    if (disc < 0 || a == 0) return false;
    double roots[2] = {(-b - std::sqrt(disc)) / (2 * a), (-b + std::sqrt(disc)) / (2 * a)};
    std::sort(roots, roots + 2);
    for (double t : roots) {
        if (t <= 0) continue;
        const double h = qz + t * dz;
        if (h < 0 || h > kHeightCone) continue;  // outside the frustum's height, or the other nappe
        p = o + d * t;
        const Vec3d radial = normalize(qr + dr * t);
        n = normalize(radial * kHeightCone + kAxis * kRadius);
        return true;
    }
    return false;
}

TEST(ConeIrradiance, LitSideMatchesLambertsFormulaUpToSilhouetteAndApex) {
    const Rendered r = renderText(kConeScene, {}, 2);
    const PerspectiveCamera camera(r.scene.camera, kWidth, kHeight);
    const std::vector<Vec3d> light = {{-1, 4.5, -1.6}, {1, 4.5, -1.6}, {1, 4.5, -0.4}, {-1, 4.5, -0.4}};
    int covered = 0, nearSilhouette = 0, nearApex = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const int m = 8;
            double sum = 0, lo = INFINITY, hi = 0;
            bool allOnCone = true;
            for (int j = 0; j < m && allOnCone; ++j)
                for (int i = 0; i < m && allOnCone; ++i) {
                    const Ray ray = camera.generateRay(float(x + (i + 0.5) / m), float(y + (j + 0.5) / m));
                    Vec3d p, n;
                    allOnCone = hitCone(Vec3d(ray.o), normalize(Vec3d(ray.d)), p, n);
                    if (!allOnCone) break;
                    const double radiance = kAlbedo / M_PI * polygonProjectedSolidAngle(p, n, light);
                    sum += radiance;
                    lo = std::min(lo, radiance);
                    hi = std::max(hi, radiance);
                }
            for (int corner = 0; corner < 4 && allOnCone; ++corner) {
                const Ray ray = camera.generateRay(float(x + corner % 2), float(y + corner / 2));
                Vec3d p, n;
                allOnCone = hitCone(Vec3d(ray.o), normalize(Vec3d(ray.d)), p, n);
            }
            if (!allOnCone) continue;
            const double expected = sum / (m * m);
            if (expected < 1e-3) continue;  // the light below the horizon everywhere in the pixel
            ++covered;
            // Pixels next to one the cone does not fill: along the silhouette, or under the apex.
            bool edge = false;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    Vec3d p, n;
                    const Ray ray = camera.generateRay(float(x + dx + 0.5), float(y + dy + 0.5));
                    edge = edge || !hitCone(Vec3d(ray.o), normalize(Vec3d(ray.d)), p, n);
                }
            nearSilhouette += edge;
            nearApex += edge && y < kHeight / 4;
            EXPECT_NEAR(r.film->rgb(x, y).r, expected, 1e-3 * expected + (hi - lo) / 4) << x << ", " << y;
        }
    // The cone fills a good part of the view, and the places pbrt-v3 gets wrong are among them.
    EXPECT_GT(covered, 300);
    EXPECT_GT(nearSilhouette, 60);
    EXPECT_GT(nearApex, 5);
}

}  // namespace
}  // namespace penumbra
