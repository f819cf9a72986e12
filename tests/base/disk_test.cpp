// Disk against the HARD_CASES.md cases that apply to a flat two-sided disk: the reference disk
// has centre (0,0,0), normal +z and radius 1. Every case runs as written and moved 1e5 from the
// origin onto an oblique normal (forPlacements); checkRay compares each ray with the reference.
#include <gtest/gtest.h>

#include <cmath>

#include "support/bounds_check.h"
#include "support/properties.h"
#include "support/shape_cases.h"
#include "support/subjects.h"

namespace penumbra::test {
namespace {

auto disk(double radius = 1) {
    return [radius](const Placement& P) { return makeDisk(P, radius); };
}
bool atOrigin(const DiskSubject& sub) { return sub.P.name == "origin"; }

TEST(Disk, Case01And02HitFromBothSides) {
    forPlacements("disk/01-02-both-sides", disk(), [](const DiskSubject& sub, CaseLog& log) {
        const Checked below = checkRay(sub.shape, sub.ref, sub.P.ray({0.3, 0.2, -5}, {0, 0, 1}), log);
        const Checked above = checkRay(sub.shape, sub.ref, sub.P.ray({0, 0, 5}, {0, 0, -1}), log);
        ASSERT_TRUE(below.hit && above.hit);
        // Two-sided: both hit, n is the disk's normal either way, never "inside".
        EXPECT_FALSE(below.s.inside || above.s.inside);
        EXPECT_LE(angleBetween(Vec3T<long double>(below.s.n), Vec3T<long double>(sub.normal)), 1e-7L);
        EXPECT_LE(angleBetween(Vec3T<long double>(above.s.n), Vec3T<long double>(sub.normal)), 1e-7L);
        if (atOrigin(sub)) {
            EXPECT_EQ(below.h.t, 5.0f);
            EXPECT_EQ(above.h.t, 5.0f);
            EXPECT_EQ(above.h.v, 1.0f);  // the centre
        }
        Rng rng(1);
        for (int i = 0; i < 300; ++i) {
            const Vec3d target = sub.interiorPoint(rng);
            const Vec3d o = target - rng.direction() * 6.0;
            const Checked c = checkRay(sub.shape, sub.ref, sub.P.ray(o, target - o), log);
            EXPECT_TRUE(c.hit || c.ambiguous);
        }
    });
}

TEST(Disk, Case05InThePlane) {
    forPlacements("disk/05-in-plane", disk(), [](const DiskSubject& sub, CaseLog& log) {
        // Policy (disk.h): a ray in the disk's plane never hits it.
        const Checked c = checkRay(sub.shape, sub.ref, sub.P.ray({-5, 0.1, 0}, {1, 0, 0}), log);
        if (atOrigin(sub)) {
            EXPECT_FALSE(c.hit);
        }
        for (const double z : {1e-6, -1e-6, 64.0 * sub.P.unit})
            checkRay(sub.shape, sub.ref, sub.P.ray({-5, 0.1, z}, {1, 0, -z / 5}), log);
    });
}

TEST(Disk, Case07FarShallow) {
    // From 1e4 away at shallow angles, aimed inside and outside the rim. (Where the float ray
    // really meets the plane is for the reference to say: a slope of 1e-4 rounded to float
    // moves it by 3e-4 already.)
    forPlacements("disk/07-far-shallow", disk(), [](const DiskSubject& sub, CaseLog& log) {
        for (const double x : {1 - 1e-5, 1 + 1e-5, 1.01, 1.5, 0.99, 0.5, 1 - 64.0 * sub.P.unit, 1 + 64.0 * sub.P.unit})
            for (const double slope : {1e-2, 1e-4}) {
                const Vec3d target(x, 0, 0), d(1, 0, -slope);
                const Checked c = checkRay(sub.shape, sub.ref, sub.P.ray(target - d * 1e4, d), log);
                if (atOrigin(sub) && std::fabs(x - 1) > 1e-3 && slope > 1e-3) {
                    EXPECT_EQ(c.hit, x < 1) << x;
                }
            }
    });
}

TEST(Disk, Case08And09FarAndHugeT) { checkFarAndHugeT("disk/08-09-camera-origin", disk()); }

// A disk has no inside: rays leaving it to either side, reflected or passing through, never
// meet it again.
TEST(Disk, Case10And11NoReintersection) {
    const SecondaryCounts counts = randomSecondaryRays(310, 300, 200, 6, [](Rng& rng, double distance, int) {
        const double radius = std::fmax(rng.logUniform(1e-3, 1e3), 4096 * ulpAt(distance));
        return makeDisk(randomPlacement(rng, distance), radius);
    });
    std::printf("[ metric   ] disk/10-11 secondary %ld (hits %ld)\n", counts.outgoing, counts.outgoingHits);
    EXPECT_GE(counts.outgoing, 300000);
    EXPECT_EQ(counts.outgoingHits, 0);
}

TEST(Disk, Case13TRange) {
    forPlacements("disk/13-t-range", disk(), [](const DiskSubject& sub, CaseLog& log) {
        tRange(sub, sub.P.ray({0.3, 0.2, -5}, {0, 0, 1}), log);
        tRange(sub, sub.P.ray({-3, 0.5, -2}, {1, -0.1, 0.7}), log);
    });
}

// #19 for a disk: sweeps across the rim from many directions; outside the band the reference
// decides, and a hit is the only one.
TEST(Disk, Case19RimSweeps) {
    forPlacements("disk/19-rim", disk(), [](const DiskSubject& sub, CaseLog& log) {
        Rng rng(19);
        for (int i = 0; i < 200; ++i) {
            const Vec3d rim = sub.rimPoint(rng), radial = normalize(Vec3d(rim.x, rim.y, 0));
            Vec3d d = rng.direction();
            if (std::fabs(d.z) < 0.05) d.z = 0.05;
            const Vec3d across = normalize(radial - d * dot(radial, d));
            for (const double k : i < 20 ? sweepOffsets() : std::vector<double>{-256, 0, 256}) {
                const Ray r = sub.P.ray(rim - d * 3.0 + across * (k * sub.P.unit), d);
                const Checked c = checkRay(sub.shape, sub.ref, r, log);
                if (c.hit) {
                    Ray beyond = r;
                    beyond.tMin = c.h.t;
                    EXPECT_FALSE(sub.shape.occluded(beyond));
                }
            }
        }
    });
}

TEST(Disk, Case09And20ExtremeMagnitudes) {
    Rng rng(920);
    const ExtremeCounts c =
        extremeInputs([](const Placement& P, double size) { return makeDisk(P, size); }, rng, 200, 100);
    expectExtremeClean("disk/09-20-extreme-magnitudes", c);
}

TEST(Disk, Case20And21InvalidRays) {
    // Also as Embree's threads run: flush-to-zero and denormals-are-zero.
    withAndWithoutFlush([] {
        for (const Placement& P : placements()) invalidRays(makeDisk(P).shape, P.ray({0.3, 0.2, -5}, {0, 0, 1}));
    });
}

TEST(Disk, Case22ScaledDirections) {
    forPlacements("disk/22-scaled", disk(), [](const DiskSubject& sub, CaseLog& log) {
        scaledDirections(sub, sub.P.ray({0.3, 0.2, -5}, {0, 0, 1}), log);
        scaledDirections(sub, sub.P.ray({-3, 0.5, -2}, {1, -0.1, 0.7}), log);
    });
}

TEST(Disk, Case23Validation) {
    EXPECT_EQ(validateDisk({0, 0, 0}, {0, 0, 2}, 1), "");
    EXPECT_EQ(validateDisk({0, 0, 0}, {0, 0, 0}, 1), "normal must be a non-zero finite vector, got (0, 0, 0)");
    EXPECT_EQ(validateDisk({0, 0, 0}, {0, NAN, 1}, 1), "normal must be a non-zero finite vector, got (0, nan, 1)");
    EXPECT_EQ(validateDisk({0, 0, 0}, {0, 0, 1}, -1), "radius must be a positive finite number, got -1");
    EXPECT_EQ(validateDisk({0, 0, INFINITY}, {0, 0, 1}, 1), "center must be a finite point, got (0, 0, inf)");
}

TEST(Disk, Case24OccludedAgreesWithIntersect) {
    Rng rng(324);
    long bad = 0;
    for (int i = 0; i < 200; ++i) {
        const double distance = i % 2 ? 0.0 : 1e5;
        bad += agreement(
            makeDisk(randomPlacement(rng, distance), std::fmax(rng.logUniform(1e-3, 1e3), 4096 * ulpAt(distance))), rng,
            500);
    }
    EXPECT_EQ(bad, 0);
}

TEST(Disk, Case27Bounds) {
    Rng rng(327);
    BoxStats stats;
    for (int i = 0; i < 200; ++i) {
        const DiskSubject sub =
            makeDisk(i % 4 ? randomPlacement(rng, i % 2 ? 0.0 : rng.logUniform(1, 1e5)) : placements()[0],
                     rng.logUniform(1e-3, 1e3));
        checkDiskBox(sub.shape.bounds(), sub.centre, sub.normal, float(sub.radius), rng, 1250, stats);
    }
    expectBoxesTight("disk/27-bounds", stats);
}

}  // namespace
}  // namespace penumbra::test
