// Lambert's polygon formula against the closed-form configuration factor of a parallel
// rectangle above a corner (HARD_CASES.md: a = 2, b = 3, h = 1.5 gives F = 0.1880837), and
// against simple limits. Arvo's Phong moment against direct quadrature over the polygon's
// area (with the quadrature's own error estimated by halving the step) and against the
// hemisphere's closed form 2π/(e + 2).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "math/polygon_moments.h"

namespace penumbra {
namespace {

double cornerFactor(double a, double b, double h) {
    const double X = a / h, Y = b / h;
    const double sx = std::sqrt(1 + X * X), sy = std::sqrt(1 + Y * Y);
    return (X / sx * std::atan(Y / sx) + Y / sy * std::atan(X / sy)) / (2 * M_PI);
}

TEST(PolygonProjectedSolidAngle, ParallelRectangleAboveCorner) {
    EXPECT_NEAR(cornerFactor(2, 3, 1.5), 0.1880837, 5e-7);
    const std::vector<Vec3d> rect = {{0, 0, 1.5}, {2, 0, 1.5}, {2, 3, 1.5}, {0, 3, 1.5}};
    // E = πL·F, and the function returns E/L.
    EXPECT_NEAR(polygonProjectedSolidAngle({0, 0, 0}, {0, 0, 1}, rect), M_PI * 0.1880837, 1e-6);
}

TEST(PolygonProjectedSolidAngle, WindingDoesNotMatter) {
    const std::vector<Vec3d> ccw = {{-1, -1, 2}, {1, -1, 2}, {1, 1, 2}, {-1, 1, 2}};
    const std::vector<Vec3d> cw(ccw.rbegin(), ccw.rend());
    EXPECT_DOUBLE_EQ(polygonProjectedSolidAngle({0, 0, 0}, {0, 0, 1}, ccw),
                     polygonProjectedSolidAngle({0, 0, 0}, {0, 0, 1}, cw));
}

TEST(PolygonProjectedSolidAngle, InfinitePlaneGivesPi) {
    const double s = 1e6;
    const std::vector<Vec3d> huge = {{-s, -s, 1}, {s, -s, 1}, {s, s, 1}, {-s, s, 1}};
    EXPECT_NEAR(polygonProjectedSolidAngle({0, 0, 0}, {0, 0, 1}, huge), M_PI, 1e-5);
}

TEST(PolygonProjectedSolidAngle, BelowHorizonIsClipped) {
    // A vertical square straddling the tangent plane: only the upper half counts, which by
    // symmetry is what a square of half the height gives.
    const std::vector<Vec3d> straddle = {{-1, 2, -1}, {1, 2, -1}, {1, 2, 1}, {-1, 2, 1}};
    const std::vector<Vec3d> upper = {{-1, 2, 0}, {1, 2, 0}, {1, 2, 1}, {-1, 2, 1}};
    EXPECT_NEAR(polygonProjectedSolidAngle({0, 0, 0}, {0, 0, 1}, straddle),
                polygonProjectedSolidAngle({0, 0, 0}, {0, 0, 1}, upper), 1e-12);
    const std::vector<Vec3d> below = {{-1, 2, -2}, {1, 2, -2}, {1, 2, -1}, {-1, 2, -1}};
    EXPECT_EQ(polygonProjectedSolidAngle({0, 0, 0}, {0, 0, 1}, below), 0.0);
}

TEST(PolygonProjectedSolidAngle, SmallDistantSquareIsCosineOverDistanceSquared) {
    // Far away, E/L → A·cosθ_receiver·cosθ_emitter / r².
    const double d = 100, half = 0.01;
    const std::vector<Vec3d> sq = {{-half, -half, d}, {half, -half, d}, {half, half, d}, {-half, half, d}};
    const Vec3d n = normalize(Vec3d(1, 0, 1));  // receiver tilted 45°
    EXPECT_NEAR(polygonProjectedSolidAngle({0, 0, 0}, n, sq), 4 * half * half * std::cos(M_PI / 4) / (d * d), 1e-12);
}

// ∫ max(0, r·ω)ᵉ max(0, n·ω) dω (zero where r·ω ≤ 0, also for e = 0) over the parallelogram corner + [0,1]·U + [0,1]·V seen from p,
// as ∫∫ f(ω) cosθ_light / d² dA by the midpoint rule on cells × cells.
double phongQuadrature(const Vec3d& p, const Vec3d& n, const Vec3d& r, int e, const Vec3d& corner, const Vec3d& U,
                       const Vec3d& V, int cells) {
    const Vec3d normal = normalize(cross(U, V));
    const double cellArea = length(cross(U, V)) / (double(cells) * cells);
    double sum = 0;
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            const Vec3d d = corner + U * ((i + 0.5) / cells) + V * ((j + 0.5) / cells) - p;
            const double d2 = lengthSquared(d);
            const Vec3d w = d / std::sqrt(d2);
            const double cosR = dot(r, w), cosN = dot(n, w);
            if (cosR > 0 && cosN > 0) sum += std::pow(cosR, e) * cosN * std::abs(dot(normal, w)) / d2;
        }
    return sum * cellArea;
}

struct PhongCase {
    const char* name;
    Vec3d n, r, corner, U, V;
};

// Receiver at the origin. The quads straddle the receiver's horizon and the lobe's, sit
// wholly inside the lobe's half-space, or lie off to the side of a tilted lobe, so that both
// clips and the unclipped path are exercised.
const PhongCase kPhongCases[] = {
    {"overhead", {0, 0, 1}, normalize(Vec3d(0.3, 0.1, 1)), {-1, -0.7, 1.5}, {2, 0, 0}, {0, 1.6, 0.2}},
    {"straddles horizon", normalize(Vec3d(0.2, 0, 1)), normalize(Vec3d(0.8, 0.1, 0.6)), {0.8, -1, -0.8}, {0, 2, 0}, {0.3, 0, 2.2}},
    {"grazing lobe", {0, 0, 1}, normalize(Vec3d(1, 0.2, 0.15)), {0.5, -1.5, 0.2}, {1.5, 0, 0.4}, {0, 3, 0}},
    {"straddles lobe plane", {0, 0, 1}, normalize(Vec3d(-0.6, 0.2, 0.77)), {-0.5, -2, 0.6}, {2.5, 0, 0.5}, {0, 3, -0.2}},
};

TEST(PolygonPhongMoment, MatchesQuadrature) {
    for (const PhongCase& c : kPhongCases)
        for (int e : {0, 1, 2, 3, 8, 33, 128}) {
            const std::vector<Vec3d> quad = {c.corner, c.corner + c.U, c.corner + c.U + c.V, c.corner + c.V};
            const double coarse = phongQuadrature({0, 0, 0}, c.n, c.r, e, c.corner, c.U, c.V, 600);
            const double fine = phongQuadrature({0, 0, 0}, c.n, c.r, e, c.corner, c.U, c.V, 1200);
            const double closed = polygonPhongMoment({0, 0, 0}, c.n, c.r, e, quad);
            // The midpoint rule's error falls 4× per halving of the step where the integrand is
            // only kinked (e ≥ 1) but 2× where it jumps (e = 0 at the lobe's plane): then the
            // fine result's error is about |fine − coarse|, so twice that bounds it.
            const double tolerance = 2 * std::abs(fine - coarse) + 1e-9 + 1e-7 * fine;
            EXPECT_NEAR(closed, fine, tolerance) << c.name << ", e = " << e;
            EXPECT_GT(fine, 1e-6) << c.name << ", e = " << e << ": a case that tests nothing";
        }
}

TEST(PolygonPhongMoment, HemisphereGivesTwoPiOverExponentPlusTwo) {
    // ∫ cos^(e+1) over the hemisphere = 2π/(e + 2): the normalisation of the Phong lobe.
    const double s = 1e7;
    const std::vector<Vec3d> huge = {{-s, -s, 1}, {s, -s, 1}, {s, s, 1}, {-s, s, 1}};
    for (int e : {0, 1, 2, 5, 64, 1000})
        EXPECT_NEAR(polygonPhongMoment({0, 0, 0}, {0, 0, 1}, {0, 0, 1}, e, huge), 2 * M_PI / (e + 2), 1e-6) << e;
}

TEST(PolygonPhongMoment, OrderZeroIsTheProjectedSolidAngleAndWindingDoesNotMatter) {
    for (const PhongCase& c : kPhongCases) {
        const std::vector<Vec3d> quad = {c.corner, c.corner + c.U, c.corner + c.U + c.V, c.corner + c.V};
        const std::vector<Vec3d> reversed(quad.rbegin(), quad.rend());
        // Order 0 about r: the projected solid angle of the part of the quad in r's half-space.
        EXPECT_NEAR(polygonPhongMoment({0, 0, 0}, c.n, c.n, 0, quad), polygonProjectedSolidAngle({0, 0, 0}, c.n, quad),
                    1e-15);
        for (int e : {1, 4, 17})
            EXPECT_NEAR(polygonPhongMoment({0, 0, 0}, c.n, c.r, e, quad),
                        polygonPhongMoment({0, 0, 0}, c.n, c.r, e, reversed), 1e-13)
                << c.name;
    }
}

TEST(PolygonPhongMoment, NothingBehindTheLobeOrTheReceiver) {
    const std::vector<Vec3d> below = {{-1, -1, -2}, {1, -1, -2}, {1, 1, -2}, {-1, 1, -2}};
    EXPECT_EQ(polygonPhongMoment({0, 0, 0}, {0, 0, 1}, {0, 0, 1}, 5, below), 0.0);
    const std::vector<Vec3d> aboveBehindLobe = {{-3, -1, 0.5}, {-2, -1, 0.5}, {-2, 1, 0.5}, {-3, 1, 0.5}};
    EXPECT_EQ(polygonPhongMoment({0, 0, 0}, {0, 0, 1}, normalize(Vec3d(1, 0, 0.1)), 5, aboveBehindLobe), 0.0);
}

}  // namespace
}  // namespace penumbra
