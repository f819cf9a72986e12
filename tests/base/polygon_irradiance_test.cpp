// Lambert's polygon formula against the closed-form configuration factor of a parallel
// rectangle above a corner (HARD_CASES.md: a = 2, b = 3, h = 1.5 gives F = 0.1880837), and
// against simple limits.
#include <gtest/gtest.h>

#include <cmath>

#include "lights/polygon_irradiance.h"

namespace penumbra {
namespace {

double cornerFactor(double a, double b, double h) {
    const double X = a / h, Y = b / h;
    const double sx = std::sqrt(1 + X * X), sy = std::sqrt(1 + Y * Y);
    return (X / sx * std::atan(Y / sx) + Y / sy * std::atan(X / sy)) / (2 * M_PI);
}

TEST(PolygonIrradiance, ParallelRectangleAboveCorner) {
    EXPECT_NEAR(cornerFactor(2, 3, 1.5), 0.1880837, 5e-7);
    const std::vector<Vec3d> rect = {{0, 0, 1.5}, {2, 0, 1.5}, {2, 3, 1.5}, {0, 3, 1.5}};
    // E = πL·F, and the function returns E/L.
    EXPECT_NEAR(polygonProjectedSolidAngle({0, 0, 0}, {0, 0, 1}, rect), M_PI * 0.1880837, 1e-6);
}

TEST(PolygonIrradiance, WindingDoesNotMatter) {
    const std::vector<Vec3d> ccw = {{-1, -1, 2}, {1, -1, 2}, {1, 1, 2}, {-1, 1, 2}};
    const std::vector<Vec3d> cw(ccw.rbegin(), ccw.rend());
    EXPECT_DOUBLE_EQ(polygonProjectedSolidAngle({0, 0, 0}, {0, 0, 1}, ccw),
                     polygonProjectedSolidAngle({0, 0, 0}, {0, 0, 1}, cw));
}

TEST(PolygonIrradiance, InfinitePlaneGivesPi) {
    const double s = 1e6;
    const std::vector<Vec3d> huge = {{-s, -s, 1}, {s, -s, 1}, {s, s, 1}, {-s, s, 1}};
    EXPECT_NEAR(polygonProjectedSolidAngle({0, 0, 0}, {0, 0, 1}, huge), M_PI, 1e-5);
}

TEST(PolygonIrradiance, BelowHorizonIsClipped) {
    // A vertical square straddling the tangent plane: only the upper half counts, which by
    // symmetry is what a square of half the height gives.
    const std::vector<Vec3d> straddle = {{-1, 2, -1}, {1, 2, -1}, {1, 2, 1}, {-1, 2, 1}};
    const std::vector<Vec3d> upper = {{-1, 2, 0}, {1, 2, 0}, {1, 2, 1}, {-1, 2, 1}};
    EXPECT_NEAR(polygonProjectedSolidAngle({0, 0, 0}, {0, 0, 1}, straddle),
                polygonProjectedSolidAngle({0, 0, 0}, {0, 0, 1}, upper), 1e-12);
    const std::vector<Vec3d> below = {{-1, 2, -2}, {1, 2, -2}, {1, 2, -1}, {-1, 2, -1}};
    EXPECT_EQ(polygonProjectedSolidAngle({0, 0, 0}, {0, 0, 1}, below), 0.0);
}

TEST(PolygonIrradiance, SmallDistantSquareIsCosineOverDistanceSquared) {
    // Far away, E/L → A·cosθ_receiver·cosθ_emitter / r².
    const double d = 100, half = 0.01;
    const std::vector<Vec3d> sq = {{-half, -half, d}, {half, -half, d}, {half, half, d}, {-half, half, d}};
    const Vec3d n = normalize(Vec3d(1, 0, 1));  // receiver tilted 45°
    EXPECT_NEAR(polygonProjectedSolidAngle({0, 0, 0}, n, sq), 4 * half * half * std::cos(M_PI / 4) / (d * d), 1e-12);
}

}  // namespace
}  // namespace penumbra
