// Dielectric Fresnel and Snell's law against HARD_CASES.md's exact values for n = 1.5, and a
// glass slab's geometry: rays leave parallel to their entry, shifted by t·sin(θi−θt)/cosθt.
#include <gtest/gtest.h>

#include <cmath>

#include "materials/fresnel.h"

namespace penumbra {
namespace {

double radians(double degrees) { return degrees * M_PI / 180; }

TEST(Fresnel, ExactValuesFromOutside) {
    const struct {
        double degrees, R;
    } cases[] = {{0, 0.04}, {45, 0.050240}, {60, 0.089187}, {80, 0.387704}, {56.3099, 0.073964}};
    for (const auto& c : cases)
        EXPECT_NEAR(fresnelDielectric(float(std::cos(radians(c.degrees))), 1.5f), c.R, 2e-6) << c.degrees << "°";
}

TEST(Fresnel, FromInsideAndTotalInternalReflection) {
    EXPECT_NEAR(fresnelDielectric(float(std::cos(radians(30))), 1 / 1.5f), 0.055190, 2e-6);
    EXPECT_EQ(fresnelDielectric(float(std::cos(radians(41.9))), 1 / 1.5f), 1.0f);
    EXPECT_LT(fresnelDielectric(float(std::cos(radians(41.7))), 1 / 1.5f), 1.0f);
    Vec3 wt;
    const float s = float(std::sin(radians(41.9))), c = float(std::cos(radians(41.9)));
    EXPECT_FALSE(refract(Vec3(s, 0, c), Vec3(0, 0, 1), 1 / 1.5f, wt));
}

TEST(Fresnel, SnellsLawAndUnitLength) {
    for (double degrees : {0.0, 10.0, 30.0, 60.0, 89.0}) {
        const float si = float(std::sin(radians(degrees))), ci = float(std::cos(radians(degrees)));
        const Vec3 wo(si, 0, ci), n(0, 0, 1);
        Vec3 wt;
        ASSERT_TRUE(refract(wo, n, 1.5f, wt));
        EXPECT_NEAR(length(wt), 1.0f, 1e-6);
        EXPECT_LT(wt.z, 0);  // into the other side
        const float sinT = std::sqrt(wt.x * wt.x + wt.y * wt.y);
        EXPECT_NEAR(si, 1.5f * sinT, 2e-6) << degrees;  // n_i sin θi = n_t sin θt
        EXPECT_LE(wt.x, 0);  // continues on the far side of the normal from wo
    }
}

TEST(Fresnel, ReflectIsAMirror) {
    const Vec3 wo = normalize(Vec3(1, 2, 3)), n(0, 0, 1);
    const Vec3 r = reflect(wo, n);
    EXPECT_NEAR(r.x, -wo.x, 1e-7);
    EXPECT_NEAR(r.y, -wo.y, 1e-7);
    EXPECT_NEAR(r.z, wo.z, 1e-7);
}

TEST(Fresnel, SlabLeavesRaysParallelAndShifted) {
    // Slab between z = 0 and z = -t; light arrives travelling along d, at angle θi.
    const double t = 2.0;
    for (double degrees : {15.0, 40.0, 70.0}) {
        const double ti = radians(degrees);
        const Vec3 d(float(std::sin(ti)), 0, float(-std::cos(ti)));
        Vec3 inside, outside;
        ASSERT_TRUE(refract(-d, Vec3(0, 0, 1), 1.5f, inside));        // enter through z = 0
        ASSERT_TRUE(refract(-inside, Vec3(0, 0, 1), 1 / 1.5f, outside));  // leave through z = -t
        EXPECT_NEAR(outside.x, d.x, 1e-6);
        EXPECT_NEAR(outside.z, d.z, 1e-6);
        // Entry at the origin; exit where the inside ray reaches z = -t; the perpendicular
        // distance between the exit ray and the undeviated line is the lateral shift.
        const Vec3d exit = Vec3d(inside) * (-t / inside.z);
        const Vec3d dd(d);
        const Vec3d perp = exit - dd * dot(exit, dd);
        const double tt = std::asin(std::sin(ti) / 1.5);
        EXPECT_NEAR(length(perp), t * std::sin(ti - tt) / std::cos(tt), 1e-6) << degrees;
    }
}

}  // namespace
}  // namespace penumbra
