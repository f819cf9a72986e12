// Sphere against the HARD_CASES.md cases that apply to it (no axis, caps, rims or apex): the
// reference ball has centre (0,0,0) and radius 1. Every case runs as written and moved 1e5 from
// the origin (forPlacements); checkRay compares each ray with the binary128 reference.
#include <gtest/gtest.h>

#include <cmath>

#include "support/bounds_check.h"
#include "support/properties.h"
#include "support/shape_cases.h"
#include "support/subjects.h"

namespace penumbra::test {
namespace {

auto sphere(double radius = 1) {
    return [radius](const Placement& P) { return makeSphere(P, radius); };
}
bool atOrigin(const SphereSubject& sub) { return sub.P.name == "origin"; }

TEST(Sphere, Case01PlainHit) {
    forPlacements("sphere/01-hit", sphere(), [](const SphereSubject& sub, CaseLog& log) {
        const Checked c = checkRay(sub.shape, sub.ref, sub.P.ray({-5, 0, 0}, {1, 0, 0}), log);
        ASSERT_TRUE(c.hit);
        EXPECT_FALSE(c.s.inside);
        if (atOrigin(sub)) {
            EXPECT_EQ(c.h.t, 4.0f);
            EXPECT_EQ(c.s.p, Vec3(-1, 0, 0));
            EXPECT_EQ(c.s.n, Vec3(-1, 0, 0));
        }
        Rng rng(1);
        for (int i = 0; i < 300; ++i) {
            const Vec3d target = rng.direction() * 0.95;
            const Vec3d o = target - rng.direction() * 6.0;
            EXPECT_TRUE(checkRay(sub.shape, sub.ref, sub.P.ray(o, target - o), log).hit);
        }
    });
}

// The (u, v) convention of sphere.h: y up, u from +z toward +x, v = 0 at the south pole.
TEST(Sphere, Parameterisation) {
    const Sphere s = Sphere::make({0, 0, 0}, 2);
    struct Expect {
        Vec3 o, d;
        float u, v;
    };
    for (const Expect& e : {Expect{{0, 0, 5}, {0, 0, -1}, 0.0f, 0.5f}, Expect{{5, 0, 0}, {-1, 0, 0}, 0.25f, 0.5f},
                            Expect{{0, 0, -5}, {0, 0, 1}, 0.5f, 0.5f}, Expect{{0, 5, 0.001f}, {0, -1, 0}, 0.0f, 1.0f},
                            Expect{{0.001f, -5, 0}, {0, 1, 0}, 0.25f, 0.0f}}) {
        ShapeHit h;
        ASSERT_TRUE(s.intersect({e.o, e.d}, h));
        EXPECT_NEAR(h.u, e.u, 1e-4f);
        EXPECT_NEAR(h.v, e.v, 1e-3f);
        const ShapeSurface su = s.surface({e.o, e.d}, h);
        if (e.v == 0.5f) {
            EXPECT_GT(dot(cross(su.dpdu, su.dpdv), su.n), 0);
        }  // outward
    }
}

TEST(Sphere, Case03And12FromInside) {
    forPlacements("sphere/03-12-inside", sphere(), [](const SphereSubject& sub, CaseLog& log) {
        const Checked c = checkRay(sub.shape, sub.ref, sub.P.ray({0, 0, 0}, {0, 0, 1}), log);
        ASSERT_TRUE(c.hit);
        EXPECT_TRUE(c.s.inside);
        if (atOrigin(sub)) {
            EXPECT_EQ(c.h.t, 1.0f);
            EXPECT_EQ(c.s.n, Vec3(0, 0, 1));
        }
        Rng rng(3);
        for (int i = 0; i < 200; ++i) {
            const Checked r = checkRay(sub.shape, sub.ref, sub.P.ray(sub.interiorPoint(rng), rng.direction()), log);
            EXPECT_TRUE(r.hit && r.s.inside);
        }
    });
}

TEST(Sphere, Case06TangentSweep) {
    forPlacements("sphere/06-tangent-sweep", sphere(), [](const SphereSubject& sub, CaseLog& log) {
        int hits = 0;
        for (const double k : sweepOffsets())
            hits += checkRay(sub.shape, sub.ref, sub.P.ray({-5, 1 + k * sub.P.unit, 0}, {1, 0, 0}), log).hit;
        EXPECT_GT(hits, 10);
        EXPECT_LT(log.ambiguous, 40);
    });
}

TEST(Sphere, Case07FarGrazing) {
    forPlacements("sphere/07-far-grazing", sphere(), [](const SphereSubject& sub, CaseLog& log) {
        for (const double y : {1 - 1e-5, 1 + 1e-5, 1.01, 1.5, 0.99, 1 - 64.0 * sub.P.unit, 1 + 64.0 * sub.P.unit}) {
            const Checked c = checkRay(sub.shape, sub.ref, sub.P.ray({-1e4, y, 0}, {1, 0, 0}), log);
            if (atOrigin(sub) || std::fabs(y - 1) > 1e-3) {
                EXPECT_EQ(c.hit, y < 1) << y;
            }
        }
    });
}

TEST(Sphere, Case08And09FarAndHugeT) { checkFarAndHugeT("sphere/08-09-camera-origin", sphere()); }

TEST(Sphere, Case10And11Reintersect) {
    const SecondaryCounts counts = randomSecondaryRays(210, 300, 200, 6, [](Rng& rng, double distance, int) {
        const double radius = std::fmax(rng.logUniform(1e-3, 1e3), 4096 * ulpAt(distance));
        return makeSphere(randomPlacement(rng, distance), radius);
    });
    expectClosedSecondaries("sphere/10-11", counts, 150000);
}

TEST(Sphere, Case13TRange) {
    forPlacements("sphere/13-t-range", sphere(), [](const SphereSubject& sub, CaseLog& log) {
        tRange(sub, sub.P.ray({-5, 0, 0}, {1, 0, 0}), log);
        tRange(sub, sub.P.ray({-3, 0.5, -2}, {1, -0.1, 0.7}), log);
    });
}

TEST(Sphere, Case09And20ExtremeMagnitudes) {
    Rng rng(920);
    const ExtremeCounts c =
        extremeInputs([](const Placement& P, double size) { return makeSphere(P, size); }, rng, 200, 100);
    expectExtremeClean("sphere/09-20-extreme-magnitudes", c);
}

TEST(Sphere, Case20And21InvalidRays) {
    // Also as Embree's threads run: flush-to-zero and denormals-are-zero.
    withAndWithoutFlush([] {
        for (const Placement& P : placements()) invalidRays(makeSphere(P).shape, P.ray({-5, 0, 0}, {1, 0, 0}));
    });
}

TEST(Sphere, Case22ScaledDirections) {
    forPlacements("sphere/22-scaled", sphere(), [](const SphereSubject& sub, CaseLog& log) {
        scaledDirections(sub, sub.P.ray({-5, 0, 0}, {1, 0, 0}), log);
        scaledDirections(sub, sub.P.ray({-3, 0.5, -2}, {1, -0.1, 0.7}), log);
    });
}

TEST(Sphere, Case23Validation) {
    EXPECT_EQ(validateSphere({1, 2, 3}, 0.5f), "");
    EXPECT_EQ(validateSphere({1, 2, 3}, 0), "radius must be a positive finite number, got 0");
    EXPECT_EQ(validateSphere({1, 2, 3}, -2), "radius must be a positive finite number, got -2");
    EXPECT_EQ(validateSphere({1, 2, 3}, NAN), "radius must be a positive finite number, got nan");
    EXPECT_EQ(validateSphere({1, 2, 3}, 1e30f), "radius must be at most 1e+18, got 1e+30");
    EXPECT_EQ(validateSphere({NAN, 2, 3}, 1), "center must be a finite point, got (nan, 2, 3)");
}

TEST(Sphere, Case24OccludedAgreesWithIntersect) {
    Rng rng(224);
    long bad = 0;
    for (int i = 0; i < 200; ++i) {
        const double distance = i % 2 ? 0.0 : 1e5;
        bad += agreement(
            makeSphere(randomPlacement(rng, distance), std::fmax(rng.logUniform(1e-3, 1e3), 4096 * ulpAt(distance))),
            rng, 500);
    }
    EXPECT_EQ(bad, 0);
}

TEST(Sphere, Case27Bounds) {
    Rng rng(227);
    BoxStats stats;
    for (int i = 0; i < 200; ++i) {
        const SphereSubject sub =
            makeSphere(randomPlacement(rng, i % 2 ? 0.0 : rng.logUniform(1, 1e5)), rng.logUniform(1e-3, 1e3));
        checkSphereBox(sub.shape.bounds(), sub.centre, float(sub.radius), rng, 1250, stats);
    }
    expectBoxesTight("sphere/27-bounds", stats);
}

}  // namespace
}  // namespace penumbra::test
