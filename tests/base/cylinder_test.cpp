// Cylinder against HARD_CASES.md. The reference shape C: axis (0,0,0)→(0,0,2), radius 1, capped.
// Every case runs twice (forPlacements): as written, and with shape and rays moved 1e5 from the
// origin onto an oblique axis, the float inputs built first and the binary128 reference computed
// from them. checkRay (support/shape_check.h) checks each ray against the reference; the
// "[ metric ]" lines give the worst t error and residual (ulps) and normal error (rad) per case.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <optional>

#include "core/fpu.h"
#include "support/bounds_check.h"
#include "support/properties.h"
#include "support/shape_cases.h"
#include "support/subjects.h"

namespace penumbra::test {
namespace {

auto cylinder(FrustumSpec spec = {}) {
    return [spec](const Placement& P) { return makeCylinder(P, spec); };
}
bool atOrigin(const CylinderSubject& sub) { return sub.P.name == "origin"; }

TEST(Cylinder, Case01PlainSideHit) {
    forPlacements("cylinder/01-side", cylinder(), [](const CylinderSubject& sub, CaseLog& log) {
        const Checked c = checkRay(sub.shape, sub.ref, sub.P.ray({-5, 0, 1}, {1, 0, 0}), log);
        ASSERT_TRUE(c.hit);
        EXPECT_EQ(c.part, RefPart::Side);
        EXPECT_FALSE(c.s.inside);
        if (atOrigin(sub)) {
            EXPECT_EQ(c.h.t, 4.0f);
            EXPECT_EQ(c.s.p, Vec3(-1, 0, 1));
            EXPECT_EQ(c.s.n, Vec3(-1, 0, 0));
        }
        // A ring of plain side hits: all azimuths, several heights and tilts.
        for (int i = 0; i < 96; ++i) {
            const double phi = 2 * M_PI * i / 96, z = 0.2 + 1.6 * (i % 5) / 4, tilt = -0.4 + 0.8 * (i % 7) / 6;
            const Vec3d radial(std::cos(phi), std::sin(phi), 0);
            const Checked r = checkRay(sub.shape, sub.ref,
                                       sub.P.ray(radial * 5 + Vec3d(0, 0, z), -radial + Vec3d(0, 0, tilt * 0.1)), log);
            EXPECT_TRUE(r.hit && r.part == RefPart::Side);
        }
    });
}

TEST(Cylinder, Case02AlongTheAxis) {
    forPlacements("cylinder/02-axis", cylinder(), [](const CylinderSubject& sub, CaseLog& log) {
        const Checked up = checkRay(sub.shape, sub.ref, sub.P.ray({0, 0, -5}, {0, 0, 1}), log);
        ASSERT_TRUE(up.hit);
        EXPECT_EQ(up.part, RefPart::BaseCap);
        const Checked down = checkRay(sub.shape, sub.ref, sub.P.ray({0, 0, 7}, {0, 0, -1}), log);
        ASSERT_TRUE(down.hit);
        EXPECT_EQ(down.part, RefPart::TopCap);
        if (atOrigin(sub)) {
            EXPECT_EQ(up.h.t, 5.0f);
            EXPECT_EQ(up.s.n, Vec3(0, 0, -1));
            EXPECT_EQ(down.h.t, 5.0f);
            EXPECT_EQ(down.s.n, Vec3(0, 0, 1));
        }
    });
    // An open tube is not hit by a ray along its axis.
    forPlacements("cylinder/02-axis-open", cylinder({1, 1, 2, false}), [](const CylinderSubject& sub, CaseLog& log) {
        EXPECT_FALSE(checkRay(sub.shape, sub.ref, sub.P.ray({0, 0, -5}, {0, 0, 1}), log).hit);
    });
}

TEST(Cylinder, Case03FromInsideOnTheAxis) {
    forPlacements("cylinder/03-inside-axis", cylinder(), [](const CylinderSubject& sub, CaseLog& log) {
        const Checked c = checkRay(sub.shape, sub.ref, sub.P.ray({0, 0, 1}, {0, 0, 1}), log);
        ASSERT_TRUE(c.hit);
        EXPECT_TRUE(sub.shape.occluded(sub.P.ray({0, 0, 1}, {0, 0, 1})));
        EXPECT_EQ(c.part, RefPart::TopCap);
        EXPECT_TRUE(c.s.inside);
        if (atOrigin(sub)) {
            EXPECT_EQ(c.h.t, 1.0f);
        }
    });
}

TEST(Cylinder, Case04ParallelInsideTheRadius) {
    forPlacements("cylinder/04-parallel-inside", cylinder(), [](const CylinderSubject& sub, CaseLog& log) {
        for (const double rho : {0.0, 0.3, 0.7, 0.99, atOrigin(sub) ? 0.9999 : 1 - 64.0 * sub.P.unit})
            for (int i = 0; i < 8; ++i) {
                const double phi = 2 * M_PI * i / 8 + 0.1;
                const Vec3d xy(rho * std::cos(phi), rho * std::sin(phi), 0);
                const Checked up = checkRay(sub.shape, sub.ref, sub.P.ray(xy + Vec3d(0, 0, -5), {0, 0, 1}), log);
                const Checked down = checkRay(sub.shape, sub.ref, sub.P.ray(xy + Vec3d(0, 0, 9), {0, 0, -1}), log);
                ASSERT_TRUE(up.hit && down.hit);
                EXPECT_EQ(up.part, RefPart::BaseCap);
                EXPECT_EQ(down.part, RefPart::TopCap);
            }
    });
}

// Policy (cylinder.h): exactly parallel, on the side surface -> the cap, at its rim; never the side.
TEST(Cylinder, Case05ParallelOnTheSurface) {
    forPlacements("cylinder/05-parallel-on-side", cylinder(), [](const CylinderSubject& sub, CaseLog& log) {
        const double far = atOrigin(sub) ? 1e-6 : 16 * sub.P.unit;  // 1e-6 is below the band 1e5 away
        for (int i = 0; i < 16; ++i) {
            const double phi = 2 * M_PI * i / 16;
            const Vec3d radial(std::cos(phi), std::sin(phi), 0);
            for (const double off : {0.0, -far, far}) {
                const Checked c =
                    checkRay(sub.shape, sub.ref, sub.P.ray(radial * (1 + off) + Vec3d(0, 0, -5), {0, 0, 1}), log);
                if (c.hit) {
                    EXPECT_EQ(c.part, RefPart::BaseCap);
                }
            }
        }
        if (atOrigin(sub)) {  // representable exactly: the policy itself
            const Checked on = checkRay(sub.shape, sub.ref, sub.P.ray({1, 0, -5}, {0, 0, 1}), log);
            ASSERT_TRUE(on.hit);
            EXPECT_EQ(on.part, RefPart::BaseCap);
            EXPECT_EQ(on.h.t, 5.0f);
            EXPECT_EQ(on.h.v, -1.0f);  // the rim
            EXPECT_FALSE(sub.shape.occluded(sub.P.ray({0, -1.000001, -5}, {0, 0, 1})));
        }
    });
    forPlacements("cylinder/05-open", cylinder({1, 1, 2, false}), [](const CylinderSubject& sub, CaseLog& log) {
        for (const double x : {0.5, 1.0, 1 - 1e-6})
            EXPECT_FALSE(checkRay(sub.shape, sub.ref, sub.P.ray({x, 0, -5}, {0, 0, 1}), log).hit);
    });
}

TEST(Cylinder, Case06TangentSweep) {
    forPlacements("cylinder/06-tangent-sweep", cylinder(), [](const CylinderSubject& sub, CaseLog& log) {
        int hits = 0;
        for (const double k : sweepOffsets()) {
            const double y = 1 + k * sub.P.unit;
            const Checked c = checkRay(sub.shape, sub.ref, sub.P.ray({-5, y, 1}, {1, 0, 0}), log);
            hits += c.hit;
            if (c.hit && !c.ambiguous && atOrigin(sub)) {
                const double yf = double(float(y));
                EXPECT_NEAR(c.h.t, 5 - std::sqrt(1 - yf * yf), 4 * ulpAt(5));
            }
        }
        EXPECT_GT(hits, 10);
        EXPECT_LT(log.ambiguous, 40);  // the band is a few ulps wide, not the sweep
    });
}

TEST(Cylinder, Case07FarGrazing) {
    forPlacements("cylinder/07-far-grazing", cylinder(), [](const CylinderSubject& sub, CaseLog& log) {
        for (const double y : {1 - 1e-5, 1 + 1e-5, 1.01, 1.5, 0.99, 1 - 64.0 * sub.P.unit, 1 + 64.0 * sub.P.unit}) {
            const Checked c = checkRay(sub.shape, sub.ref, sub.P.ray({-1e4, y, 1}, {1, 0, 0}), log);
            if (atOrigin(sub) || std::fabs(y - 1) > 1e-3) {
                EXPECT_EQ(c.hit, y < 1) << y;
            }
        }
    });
}

TEST(Cylinder, Case08FarShapeCameraAtOrigin) {
    const CylinderSubject sub = makeCylinder(placements()[1]);
    CaseLog log("cylinder/08-far-camera-origin/far-oblique");
    Rng rng(8);
    int misses = 0;
    for (int i = 0; i < 2000; ++i) {
        // Aim at the axis, or anywhere well inside.
        const Vec3d target = i % 2 ? Vec3d(0, 0, rng.uniform(0.01, 1.99)) : sub.interiorPoint(rng);
        Ray r;
        r.o = {0, 0, 0};
        r.d = Vec3(normalize(Vec3d(sub.P.point(target))));
        const Checked c = checkRay(sub.shape, sub.ref, r, log);
        misses += !c.hit && !c.ambiguous;
    }
    EXPECT_EQ(misses, 0);
    log.report();
}

TEST(Cylinder, Case09HugeT) {
    Placement P = placements()[1];
    P.shift = P.shift * 10.0;  // 1e6 away
    P.unit = float(ulpAt(1e6));
    const CylinderSubject sub = makeCylinder(P);
    CaseLog log("cylinder/09-huge-t/1e6");
    Rng rng(9);
    for (int i = 0; i < 500; ++i) {
        const Vec3 target = P.point(Vec3d(0, 0, rng.uniform(0.01, 1.99)));
        for (const float scale : {1.0f, 1e-18f, 1e18f}) {  // |d|² beyond float's range either way
            Ray r;
            r.o = {0, 0, 0};
            r.d = Vec3(normalize(Vec3d(target))) * scale;
            const Checked c = checkRay(sub.shape, sub.ref, r, log);
            ASSERT_TRUE(c.hit);
            EXPECT_LE(std::fabs(double(c.h.t) / double(c.ref.t) - 1), 1e-6);
        }
    }
    log.report();
}

TEST(Cylinder, Case10And11Reintersect) {
    // Random cylinders (needles and coins among them), near the origin and far from it.
    const auto start = std::chrono::steady_clock::now();
    const SecondaryCounts counts = randomSecondaryRays(10, 500, 560, 8, [](Rng& rng, double distance, int) {
        return makeCylinder(randomPlacement(rng, distance), randomFrustumSpec(rng, distance));
    });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char took[32];
    std::snprintf(took, sizeof took, ", %.2f s", seconds);
    expectClosedSecondaries("cylinder/10-11", counts, 1000000, took);
}

TEST(Cylinder, Case12FromInsideTowardTheSide) {
    forPlacements("cylinder/12-inside-to-side", cylinder(), [](const CylinderSubject& sub, CaseLog& log) {
        const Checked c = checkRay(sub.shape, sub.ref, sub.P.ray({0, 0, 1}, {1, 0, 0}), log);
        ASSERT_TRUE(c.hit);
        EXPECT_EQ(c.part, RefPart::Side);
        EXPECT_TRUE(c.s.inside);
        if (atOrigin(sub)) {
            EXPECT_EQ(c.h.t, 1.0f);
            EXPECT_EQ(c.s.n, Vec3(1, 0, 0));
        }
        Rng rng(12);
        for (int i = 0; i < 200; ++i) {
            const Vec3d o = sub.interiorPoint(rng), d = rng.direction();
            const Checked r = checkRay(sub.shape, sub.ref, sub.P.ray(o, d), log);
            EXPECT_TRUE(r.hit && r.s.inside);
        }
    });
}

TEST(Cylinder, Case13TRange) {
    forPlacements("cylinder/13-t-range", cylinder(), [](const CylinderSubject& sub, CaseLog& log) {
        tRange(sub, sub.P.ray({-5, 0, 1}, {1, 0, 0}), log);
        tRange(sub, sub.P.ray({-3, 0.5, -2}, {1, 0.1, 1}), log);
        tRange(sub, sub.P.ray({0.2, -0.1, -4}, {0, 0, 1}), log);
    });
}

TEST(Cylinder, Case18NeedleAndCoin) {
    forPlacements(
        "cylinder/18-needle", cylinder({1e-4, 1e-4, 1, true}),
        [](const CylinderSubject& sub, CaseLog& log) { needleRays(sub, log); }, placementsWithNear());
    forPlacements(
        "cylinder/18-coin", cylinder({1, 1, 1e-4, true}),
        [](const CylinderSubject& sub, CaseLog& log) {
            const int rimHits = coinRays(sub, log, 0.9);
            if (atOrigin(sub)) {
                EXPECT_GT(rimHits, 250);
            }
        },
        placementsWithNear());
}

TEST(Cylinder, Case19RimWatertight) {
    forPlacements("cylinder/19-rim", cylinder(),
                  [](const CylinderSubject& sub, CaseLog& log) { rimWatertight(sub, log, 19); });
    forPlacements("cylinder/19-rim-coin", cylinder({1, 1, 1e-3, true}),
                  [](const CylinderSubject& sub, CaseLog& log) { rimWatertight(sub, log, 191); });
}

TEST(Cylinder, Case09And20ExtremeMagnitudes) {
    Rng rng(920);
    const ExtremeCounts c = extremeInputs(
        [](const Placement& P, double size) { return makeCylinder(P, {size, size, size * 2, true}); }, rng, 200, 100);
    expectExtremeClean("cylinder/09-20-extreme-magnitudes", c);
}

TEST(Cylinder, Case20And21InvalidRays) {
    // Also as Embree's threads run: flush-to-zero and denormals-are-zero.
    withAndWithoutFlush([] {
        for (const Placement& P : placements()) {
            const CylinderSubject sub = makeCylinder(P);
            invalidRays(sub.shape, P.ray({-5, 0, 1}, {1, 0, 0}));
        }
    });
}

TEST(Cylinder, Case22ScaledDirections) {
    forPlacements("cylinder/22-scaled", cylinder(), [](const CylinderSubject& sub, CaseLog& log) {
        scaledDirections(sub, sub.P.ray({-5, 0, 1}, {1, 0, 0}), log);
        scaledDirections(sub, sub.P.ray({-3, 0.5, -2}, {1, 0.1, 1}), log);
    });
}

TEST(Cylinder, Case23Validation) {
    EXPECT_EQ(validateCylinder({0, 0, 0}, {0, 0, 2}, 1), "");
    EXPECT_EQ(validateCylinder({0, 0, 0}, {0, 0, 2}, -1), "radius must be a positive finite number, got -1");
    EXPECT_EQ(validateCylinder({0, 0, 0}, {0, 0, 2}, 0), "radius must be a positive finite number, got 0");
    EXPECT_EQ(validateCylinder({0, 0, 0}, {0, 0, 2}, NAN), "radius must be a positive finite number, got nan");
    EXPECT_EQ(validateCylinder({0, 0, 0}, {0, 0, 2}, INFINITY), "radius must be a positive finite number, got inf");
    EXPECT_EQ(validateCylinder({1, 2, 3}, {1, 2, 3}, 1), "base and top must differ, both are (1, 2, 3)");
    EXPECT_EQ(validateCylinder({0, NAN, 0}, {0, 0, 2}, 1), "base must be a finite point, got (0, nan, 0)");
    EXPECT_EQ(validateCylinder({0, 0, 0}, {0, 0, 2e30f}, 1),
              "top must lie within ±1e+18 of the origin, got (0, 0, 2e+30)");
}

TEST(Cylinder, Case24OccludedAgreesWithIntersect) {
    Rng rng(24);
    long bad = 0;
    for (int i = 0; i < 200; ++i) {
        std::optional<ScopedFlushDenormals> ftz;  // the last quarter with flush-to-zero
        if (i >= 150) ftz.emplace();
        const double distance = i % 2 ? 0.0 : 1e5;
        FrustumSpec spec = randomFrustumSpec(rng, distance);
        spec.caps = i % 4 != 0;
        bad += agreement(makeCylinder(randomPlacement(rng, distance), spec), rng, 500);
    }
    EXPECT_EQ(bad, 0);
}

TEST(Cylinder, Case27Bounds) {
    Rng rng(27);
    BoxStats stats;
    for (int i = 0; i < 400; ++i) {
        // Random orientations; a quarter of them exactly axis-aligned. Any size (no 2^12-ulp rule).
        FrustumSpec spec;
        spec.r0 = rng.logUniform(1e-3, 10);
        spec.height = spec.r0 * rng.logUniform(1e-3, 1e3);
        const CylinderSubject sub =
            makeCylinder(i % 4 ? randomPlacement(rng, i % 2 ? 0.0 : 1e5) : placements()[0], spec);
        if (!sub.invalid.empty()) continue;
        checkFrustumBox(sub.shape.bounds(), sub.base, sub.top, float(spec.r0), float(spec.r0), rng, 2500, stats);
    }
    expectBoxesTight("cylinder/27-bounds", stats);
}

}  // namespace
}  // namespace penumbra::test
