// Solid-angle sampling of rectangles (Ureña et al. 2013): the solid angle is exact, samples
// lie on the rectangle, the estimator with pdf 1/Ω is unbiased for the projected solid angle
// (checked against Lambert's formula at 6 standard errors), and its cells are equal in solid
// angle (a stratified grid of (u, v) gives cells of Ω/n² each).
#include <gtest/gtest.h>

#include <cmath>

#include "math/polygon_moments.h"
#include "lights/spherical_rectangle.h"
#include "math/hash.h"

namespace penumbra {
namespace {

// Solid angle of a rectangle by brute-force integration of cosθ/r² over its area.
double solidAngleByIntegration(const Vec3d& o, const Vec3d& s, const Vec3d& ex, const Vec3d& ey) {
    const int n = 800;
    const Vec3d normal = normalize(cross(ex, ey));
    const double cellArea = length(cross(ex, ey)) / (n * n);
    double sum = 0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const Vec3d d = s + ex * ((i + 0.5) / n) + ey * ((j + 0.5) / n) - o;
            const double r2 = dot(d, d);
            sum += std::abs(dot(d, normal)) / (r2 * std::sqrt(r2)) * cellArea;
        }
    return sum;
}

struct Config {
    Vec3d o, s, ex, ey;
};
const Config kConfigs[] = {
    {{0, 0, 0}, {-0.5, -0.5, 1}, {1, 0, 0}, {0, 1, 0}},        // centred above
    {{0.3, 0.1, 0}, {1, 2, 0.5}, {0, 0, 3}, {0, 2, 0}},        // off to the side, vertical
    {{0, 0, 0}, {-1, 3, -2}, {2, 0, 0}, {0, 0, 1}},            // grazing
    {{5, 5, 5}, {-20, -20, 0}, {40, 0, 0}, {0, 40, 0}},        // large and close
};

TEST(SphericalRectangle, SolidAngleIsExact) {
    for (const Config& c : kConfigs) {
        SphericalRectangle r;
        ASSERT_TRUE(r.init(c.o, c.s, c.ex, c.ey));
        EXPECT_NEAR(r.solidAngle(), solidAngleByIntegration(c.o, c.s, c.ex, c.ey), 2e-5 * r.solidAngle());
    }
}

TEST(SphericalRectangle, SamplesLieOnTheRectangle) {
    for (const Config& c : kConfigs) {
        SphericalRectangle r;
        ASSERT_TRUE(r.init(c.o, c.s, c.ex, c.ey));
        const Vec3d n = normalize(cross(c.ex, c.ey));
        for (int j = 0; j <= 16; ++j)
            for (int i = 0; i <= 16; ++i) {
                const Vec3d p = r.sample(std::min(i / 16.0, 1 - 1e-12), std::min(j / 16.0, 1 - 1e-12)) - c.s;
                EXPECT_NEAR(dot(p, n), 0, 1e-9 * length(c.ex));
                const double a = dot(p, c.ex) / dot(c.ex, c.ex), b = dot(p, c.ey) / dot(c.ey, c.ey);
                EXPECT_GE(a, -1e-9);
                EXPECT_LE(a, 1 + 1e-9);
                EXPECT_GE(b, -1e-9);
                EXPECT_LE(b, 1 + 1e-9);
            }
    }
}

TEST(SphericalRectangle, EstimatesProjectedSolidAngleWithoutBias) {
    // E/L at o with normal n = ∫ cosθ dω, estimated as Ω · mean(cosθ) of solid-angle samples.
    for (const Config& c : kConfigs) {
        SphericalRectangle r;
        ASSERT_TRUE(r.init(c.o, c.s, c.ex, c.ey));
        const Vec3d n = normalize(c.s + (c.ex + c.ey) * 0.5 - c.o);  // facing the rectangle
        const std::vector<Vec3d> polygon = {c.s, c.s + c.ex, c.s + c.ex + c.ey, c.s + c.ey};
        const double exact = polygonProjectedSolidAngle(c.o, n, polygon);
        const int count = 200000;
        double sum = 0, sum2 = 0;
        SampleStream rng(hashWords(1, 2));
        for (int i = 0; i < count; ++i) {
            const Vec3d wi = normalize(r.sample(rng.next(), rng.next()) - c.o);
            const double x = r.solidAngle() * std::max(0.0, dot(wi, n));
            sum += x;
            sum2 += x * x;
        }
        const double mean = sum / count, standardError = std::sqrt((sum2 / count - mean * mean) / count);
        EXPECT_NEAR(mean, exact, 6 * standardError + 1e-12);
    }
}

TEST(SphericalRectangle, EqualCellsHaveEqualSolidAngle) {
    // The map is area-preserving: cell (i, j) of an n×n grid of (u, v) maps to a region of
    // solid angle Ω/n², measured by splitting its image into small spherical triangles
    // (Van Oosterom–Strackee).
    const Config& c = kConfigs[1];
    SphericalRectangle r;
    ASSERT_TRUE(r.init(c.o, c.s, c.ex, c.ey));
    auto triangle = [&](const Vec3d& a, const Vec3d& b, const Vec3d& d) {
        const Vec3d x = normalize(a - c.o), y = normalize(b - c.o), z = normalize(d - c.o);
        return 2 * std::atan2(std::abs(dot(x, cross(y, z))), 1 + dot(x, y) + dot(y, z) + dot(z, x));
    };
    const int n = 8;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double u0 = double(i) / n, u1 = double(i + 1) / n - 1e-12, v0 = double(j) / n, v1 = double(j + 1) / n - 1e-12;
            // The cell's image is not bounded by great circles; sum many small triangles.
            double omega = 0;
            const int m = 16;
            for (int b = 0; b < m; ++b)
                for (int a = 0; a < m; ++a) {
                    const double ua = u0 + (u1 - u0) * a / m, ub = u0 + (u1 - u0) * (a + 1) / m;
                    const double va = v0 + (v1 - v0) * b / m, vb = v0 + (v1 - v0) * (b + 1) / m;
                    const Vec3d q00 = r.sample(ua, va), q10 = r.sample(ub, va), q01 = r.sample(ua, vb), q11 = r.sample(ub, vb);
                    omega += triangle(q00, q10, q11) + triangle(q00, q11, q01);
                }
            EXPECT_NEAR(omega, r.solidAngle() / (n * n), 1e-3 * r.solidAngle() / (n * n)) << i << "," << j;
        }
}

TEST(SphericalRectangle, RejectsPointsInThePlane) {
    SphericalRectangle r;
    EXPECT_FALSE(r.init({0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}));
}

}  // namespace
}  // namespace penumbra
