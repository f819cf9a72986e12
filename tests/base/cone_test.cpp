// Cone frustum against HARD_CASES.md. Reference shapes on the axis (0,0,0)→(0,0,2): the frustum
// K (r0 = 1 at the base, r1 = 0.5 at the top), and the pointed cones with the apex at the base
// (r0 = 0, r1 = 1) or at the top (r0 = 1, r1 = 0), all capped. Every case runs as written and
// moved 1e5 from the origin onto an oblique axis (forPlacements); checkRay compares each ray with
// the binary128 reference; "[ metric ]" lines give the worst errors per case.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "core/fpu.h"
#include "support/bounds_check.h"
#include "support/properties.h"
#include "support/shape_cases.h"
#include "support/subjects.h"

namespace penumbra::test {
namespace {

const FrustumSpec kFrustum{1, 0.5, 2, true};
const FrustumSpec kApexAtBase{0, 1, 2, true};
const FrustumSpec kApexAtTop{1, 0, 2, true};

const char* specName(const FrustumSpec& s) {
    return s.r0 == 0 ? "apex-at-base" : (s.r1 == 0 ? "apex-at-top" : "frustum");
}

auto cone(FrustumSpec spec) {
    return [spec](const Placement& P) { return makeCone(P, spec); };
}
bool atOrigin(const ConeSubject& sub) { return sub.P.name == "origin"; }

TEST(Cone, Case01PlainSideHit) {
    forPlacements("cone/01-side", cone(kFrustum), [](const ConeSubject& sub, CaseLog& log) {
        const Checked c = checkRay(sub.shape, sub.ref, sub.P.ray({-5, 0, 1}, {1, 0, 0}), log);
        ASSERT_TRUE(c.hit);
        EXPECT_EQ(c.part, RefPart::Side);
        EXPECT_FALSE(c.s.inside);
        if (atOrigin(sub)) {
            EXPECT_EQ(c.h.t, 4.25f);  // radius 0.75 at z = 1
            EXPECT_LE(angleBetween(Vec3T<long double>(c.s.n), {-1, 0, 0.25L}), 1e-7L);
        }
    });
    // A ring of side hits at all azimuths, heights and tilts, on the frustum and the pointed cones
    // (whose thin ends some tilted rays pass by: checkRay holds them to the reference).
    for (const FrustumSpec& spec : {kFrustum, kApexAtBase, kApexAtTop})
        forPlacements(std::string("cone/01-side-ring-") + specName(spec), cone(spec),
                      [spec](const ConeSubject& sub, CaseLog& log) {
                          for (int i = 0; i < 96; ++i) {
                              const double phi = 2 * M_PI * i / 96, z = 0.2 + 1.6 * (i % 5) / 4,
                                           tilt = -0.4 + 0.8 * (i % 7) / 6;
                              const Vec3d radial(std::cos(phi), std::sin(phi), 0);
                              const Checked r = checkRay(
                                  sub.shape, sub.ref,
                                  sub.P.ray(radial * 5 + Vec3d(0, 0, z), -radial + Vec3d(0, 0, tilt * 0.1)), log);
                              if (spec.r0 > 0 && spec.r1 > 0) {
                                  EXPECT_TRUE(r.hit && r.part == RefPart::Side);
                              }
                          }
                      });
}

TEST(Cone, Case02And03AlongTheAxis) {
    forPlacements("cone/02-axis", cone(kFrustum), [](const ConeSubject& sub, CaseLog& log) {
        const Checked up = checkRay(sub.shape, sub.ref, sub.P.ray({0, 0, -5}, {0, 0, 1}), log);
        const Checked down = checkRay(sub.shape, sub.ref, sub.P.ray({0, 0, 7}, {0, 0, -1}), log);
        const Checked inside = checkRay(sub.shape, sub.ref, sub.P.ray({0, 0, 1}, {0, 0, 1}), log);
        ASSERT_TRUE(up.hit && down.hit && inside.hit);
        EXPECT_EQ(up.part, RefPart::BaseCap);
        EXPECT_EQ(down.part, RefPart::TopCap);
        EXPECT_EQ(inside.part, RefPart::TopCap);
        EXPECT_TRUE(inside.s.inside);
        if (atOrigin(sub)) {
            EXPECT_EQ(up.h.t, 5.0f);
            EXPECT_EQ(down.h.t, 5.0f);
            EXPECT_EQ(inside.h.t, 1.0f);
        }
    });
    // Into the apex along the axis: the apex point, either part, a finite unit normal.
    for (const FrustumSpec& spec : {kApexAtBase, kApexAtTop})
        forPlacements(
            std::string("cone/02-axis-") + specName(spec), cone(spec), [spec](const ConeSubject& sub, CaseLog& log) {
                const bool apexBelow = spec.r0 == 0;
                const Checked c = checkRay(
                    sub.shape, sub.ref, sub.P.ray({0, 0, apexBelow ? -5.0 : 7.0}, {0, 0, apexBelow ? 1.0 : -1.0}), log);
                ASSERT_TRUE(c.hit);
                EXPECT_NEAR(c.h.t, 5.0f, 1e-5f * (atOrigin(sub) ? 1 : 1e3f));
                const Checked in =
                    checkRay(sub.shape, sub.ref, sub.P.ray({0, 0, 1}, {0, 0, apexBelow ? -1.0 : 1.0}), log);
                ASSERT_TRUE(in.hit);
                EXPECT_TRUE(in.s.inside);
            });
}

TEST(Cone, Case04ParallelToTheAxis) {
    forPlacements("cone/04-parallel", cone(kFrustum), [](const ConeSubject& sub, CaseLog& log) {
        for (const double rho : {0.0, 0.3, 0.49, 0.6, 0.75, 0.9, 0.99})
            for (int i = 0; i < 8; ++i) {
                const double phi = 2 * M_PI * i / 8 + 0.1;
                const Vec3d xy(rho * std::cos(phi), rho * std::sin(phi), 0);
                const Checked up = checkRay(sub.shape, sub.ref, sub.P.ray(xy + Vec3d(0, 0, -5), {0, 0, 1}), log);
                const Checked down = checkRay(sub.shape, sub.ref, sub.P.ray(xy + Vec3d(0, 0, 9), {0, 0, -1}), log);
                ASSERT_TRUE(up.hit && down.hit);
                EXPECT_EQ(up.part, RefPart::BaseCap);
                // From above: the top cap inside its radius 0.5, the slanted side outside it.
                EXPECT_EQ(down.part, rho < 0.5 ? RefPart::TopCap : RefPart::Side);
                if (rho == 0.75 && atOrigin(sub)) {
                    EXPECT_NEAR(down.h.t, 8.0f, 4e-6f);
                }
            }
    });
}

// The cone's case 5: a ray along a generator line of the side, on it and 1e-6 off it. The side
// equation degenerates (a = b = 0 on it); whatever rounding makes of it, no NaN, and agreement.
TEST(Cone, Case05AlongAGenerator) {
    forPlacements("cone/05-generator", cone(kFrustum), [](const ConeSubject& sub, CaseLog& log) {
        const double off = atOrigin(sub) ? 1e-6 : 16 * sub.P.unit;
        for (int i = 0; i < 16; ++i) {
            const double phi = 2 * M_PI * i / 16;
            const Vec3d radial(std::cos(phi), std::sin(phi), 0), g = radial * -0.5 + Vec3d(0, 0, 2);
            for (const double k : {0.0, -off, off}) {
                const Checked c = checkRay(sub.shape, sub.ref, sub.P.ray(radial * (1 + k) - g * 2, g), log);
                if (k < 0) {
                    EXPECT_TRUE(c.hit);
                }  // inside the side: enters through the base cap
            }
        }
    });
}

TEST(Cone, Case06TangentSweep) {
    forPlacements("cone/06-tangent-sweep", cone(kFrustum), [](const ConeSubject& sub, CaseLog& log) {
        int hits = 0;
        for (const double k : sweepOffsets())
            hits += checkRay(sub.shape, sub.ref, sub.P.ray({-5, 0.75 + k * sub.P.unit, 1}, {1, 0, 0}), log).hit;
        EXPECT_GT(hits, 10);
        EXPECT_LT(log.ambiguous, 40);
    });
}

TEST(Cone, Case07FarGrazing) {
    forPlacements("cone/07-far-grazing", cone(kFrustum), [](const ConeSubject& sub, CaseLog& log) {
        for (const double y :
             {0.75 - 1e-5, 0.75 + 1e-5, 0.76, 1.1, 0.7, 0.75 - 64.0 * sub.P.unit, 0.75 + 64.0 * sub.P.unit}) {
            const Checked c = checkRay(sub.shape, sub.ref, sub.P.ray({-1e4, y, 1}, {1, 0, 0}), log);
            if (atOrigin(sub) || std::fabs(y - 0.75) > 1e-3) {
                EXPECT_EQ(c.hit, y < 0.75) << y;
            }
        }
    });
}

TEST(Cone, Case08And09FarAndHugeT) {
    for (const double distance : {1.0, 10.0}) {
        const Placement P = farOblique(distance);
        for (const FrustumSpec& spec : {kFrustum, kApexAtBase}) {
            const ConeSubject sub = makeCone(P, spec);
            CaseLog log(std::string("cone/08-09-camera-origin/") + farName(distance) + (spec.r0 == 0 ? "-apex" : ""));
            // Aim at the axis, or anywhere inside.
            farAndHugeTRays(sub, log, [](const ConeSubject& s, int i, Rng& rng) {
                return i % 2 ? Vec3d(0, 0, rng.uniform(0.1, 1.9)) : s.interiorPoint(rng);
            });
        }
    }
}

TEST(Cone, Case10And11Reintersect) {
    const SecondaryCounts counts = randomSecondaryRays(110, 300, 200, 6, [](Rng& rng, double distance, int i) {
        FrustumSpec spec = randomFrustumSpec(rng, distance, 0, 2);
        if (i % 5 == 0) spec.r1 = 0;  // pointed
        return makeCone(randomPlacement(rng, distance), spec);
    });
    expectClosedSecondaries("cone/10-11", counts, 150000);
}

TEST(Cone, Case12FromInsideTowardTheSide) {
    forPlacements("cone/12-inside-to-side", cone(kFrustum), [](const ConeSubject& sub, CaseLog& log) {
        const Checked c = checkRay(sub.shape, sub.ref, sub.P.ray({0, 0, 1}, {1, 0, 0}), log);
        ASSERT_TRUE(c.hit);
        EXPECT_EQ(c.part, RefPart::Side);
        EXPECT_TRUE(c.s.inside);
        if (atOrigin(sub)) {
            EXPECT_EQ(c.h.t, 0.75f);
        }
        Rng rng(12);
        for (int i = 0; i < 200; ++i) {
            const Checked r = checkRay(sub.shape, sub.ref, sub.P.ray(sub.interiorPoint(rng), rng.direction()), log);
            EXPECT_TRUE(r.hit && r.s.inside);
        }
    });
}

TEST(Cone, Case13TRange) {
    forPlacements("cone/13-t-range", cone(kFrustum), [](const ConeSubject& sub, CaseLog& log) {
        tRange(sub, sub.P.ray({-5, 0, 1}, {1, 0, 0}), log);
        tRange(sub, sub.P.ray({-3, 0.2, -2}, {1, 0.05, 1.2}), log);
        tRange(sub, sub.P.ray({0.2, -0.1, -4}, {0, 0, 1}), log);
    });
}

TEST(Cone, Case14JustAboveTheApex) {
    forPlacements("cone/14-above-apex", cone(kApexAtBase), [](const ConeSubject& sub, CaseLog& log) {
        for (const double h : {1e-1, 1e-3, 1e-5, 1e-7, 64.0 * sub.P.unit, 8.0 * sub.P.unit}) {
            const Checked c = checkRay(sub.shape, sub.ref, sub.P.ray({-5, 0, h}, {1, 0, 0}), log);
            if (c.hit) {
                EXPECT_TRUE(isFinite(c.s.n) && std::fabs(length(c.s.n) - 1) < 1e-6f);
            }
            if (atOrigin(sub)) {
                ASSERT_TRUE(c.hit) << h;
                EXPECT_EQ(c.part, RefPart::Side);
                EXPECT_NEAR(c.h.t, 5 - h / 2, 4 * ulpAt(5));  // radius h/2 at height h
            }
            // Oblique, from above and below the apex plane.
            checkRay(sub.shape, sub.ref, sub.P.ray({-5, 0.3 * h, h + 1}, {5, 0, -1}), log);
            checkRay(sub.shape, sub.ref, sub.P.ray({-5, -0.2 * h, h - 1}, {5, 0.1 * h, 1}), log);
        }
    });
}

TEST(Cone, Case15ThroughTheApex) {
    forPlacements("cone/15-through-apex", cone(kApexAtBase), [](const ConeSubject& sub, CaseLog& log) {
        Rng rng(15);
        for (int i = 0; i < 200; ++i) {
            const Vec3d d = rng.direction();
            const Checked c = checkRay(sub.shape, sub.ref, sub.P.ray(d * -5.0, d), log);  // through (0,0,0)
            if (c.hit) {
                EXPECT_TRUE(isFinite(c.s.n) && isFinite(c.h.ng) && std::fabs(length(c.s.n) - 1) < 1e-6f);
            }
        }
    });
}

TEST(Cone, Case16OtherNappe) {
    forPlacements("cone/16-other-nappe", cone(kApexAtBase), [](const ConeSubject& sub, CaseLog& log) {
        // Across the mirror nappe below the apex (radius 0.5 at z = -1): a miss.
        for (const double z : {-0.1, -1.0, -3.0}) {
            EXPECT_FALSE(checkRay(sub.shape, sub.ref, sub.P.ray({-5, 0, z}, {1, 0, 0}), log).hit) << z;
            EXPECT_FALSE(checkRay(sub.shape, sub.ref, sub.P.ray({-5, 0.1, z - 0.5}, {1, 0, 0.1}), log).hit) << z;
        }
        // Steeper than the side: through the lower nappe and then into the frustum from below.
        const Checked steep = checkRay(sub.shape, sub.ref, sub.P.ray({-0.2, 0, -5}, {0.02, 0, 1}), log);
        EXPECT_TRUE(steep.hit);
        // The same line the other way round: out of the frustum first, never the lower nappe.
        const Checked back = checkRay(sub.shape, sub.ref, sub.P.ray({-0.2 + 0.02 * 6, 0, 1}, {-0.02, 0, -1}), log);
        EXPECT_TRUE(back.hit && back.s.inside);
    });
}

TEST(Cone, Case17NearCylinder) {
    for (const double delta : {0.0, 1e-7, 1e-4, 1e-2}) {
        char label[64];
        std::snprintf(label, sizeof label, "cone/17-near-cylinder-%g", delta);
        forPlacements(label, cone({1, 1 + delta, 2, true}), [delta](const ConeSubject& sub, CaseLog& log) {
            const CylinderSubject cyl = makeCylinder(placements()[atOrigin(sub) ? 0 : 1], {1, 1, 2, true});
            Rng rng(17);
            double worst = 0;
            for (int i = 0; i < 300; ++i) {
                const Ray r = primaryRay(cyl, rng, i % 3 == 0);
                const Checked k = checkRay(sub.shape, sub.ref, r, log);
                ShapeHit hc;
                const bool hitCyl = cyl.shape.intersect(r, hc);
                if (!k.hit || !hitCyl || k.ambiguous || k.part != axialPartOf(hc)) continue;
                // The radii differ by delta; a surface moved by delta moves t by delta / cos θ.
                const double cosTheta = std::fabs(double(dot(normalize(r.d), cyl.shape.surface(r, hc).n)));
                const double dt = std::fabs(double(k.h.t) - double(hc.t)) * std::fmax(cosTheta, 1e-3);
                const double allowed = 1.01 * delta + 8 * ulpAt(std::fmax(double(maxComponent(abs(r.o))), 2.0));
                worst = std::fmax(worst, dt / allowed);
                EXPECT_LE(dt, allowed) << "delta " << delta;
            }
            std::printf("[ metric   ] %s: |t_cone - t_cylinder|·cos θ <= %.3f of (delta + 8 ulp)\n", log.name.c_str(),
                        worst);
        });
    }
}

TEST(Cone, Case18NeedleAndCoin) {
    forPlacements(
        "cone/18-needle", cone({1e-4, 0.5e-4, 1, true}),
        [](const ConeSubject& sub, CaseLog& log) { needleRays(sub, log); }, placementsWithNear());
    forPlacements(
        "cone/18-coin", cone({1, 0.9, 1e-4, true}),
        [](const ConeSubject& sub, CaseLog& log) { coinRays(sub, log, 0.8); }, placementsWithNear());
}

TEST(Cone, Case19RimWatertight) {
    forPlacements("cone/19-rim", cone(kFrustum),
                  [](const ConeSubject& sub, CaseLog& log) { rimWatertight(sub, log, 19); });
    forPlacements("cone/19-rim-pointed", cone(kApexAtTop),
                  [](const ConeSubject& sub, CaseLog& log) { rimWatertight(sub, log, 192); });
    forPlacements("cone/19-rim-flat", cone({1, 2, 0.01, true}),
                  [](const ConeSubject& sub, CaseLog& log) { rimWatertight(sub, log, 193); });
}

TEST(Cone, Case09And20ExtremeMagnitudes) {
    Rng rng(920);
    const ExtremeCounts c = extremeInputs(
        [](const Placement& P, double size) { return makeCone(P, {size, size * 0.3, size * 2, true}); }, rng, 200, 100);
    expectExtremeClean("cone/09-20-extreme-magnitudes", c);
}

TEST(Cone, Case20And21InvalidRays) {
    // Also as Embree's threads run: flush-to-zero and denormals-are-zero.
    withAndWithoutFlush([] {
        for (const Placement& P : placements())
            for (const FrustumSpec& spec : {kFrustum, kApexAtBase})
                invalidRays(makeCone(P, spec).shape, P.ray({-5, 0, 1}, {1, 0, 0}));
    });
}

TEST(Cone, Case22ScaledDirections) {
    forPlacements("cone/22-scaled", cone(kFrustum), [](const ConeSubject& sub, CaseLog& log) {
        scaledDirections(sub, sub.P.ray({-5, 0, 1}, {1, 0, 0}), log);
        scaledDirections(sub, sub.P.ray({-3, 0.2, -2}, {1, 0.05, 1.2}), log);
    });
}

TEST(Cone, Case23Validation) {
    EXPECT_EQ(validateCone({0, 0, 0}, {0, 0, 2}, 1, 0.5f), "");
    EXPECT_EQ(validateCone({0, 0, 0}, {0, 0, 2}, 1, 0), "");  // pointed
    EXPECT_EQ(validateCone({0, 0, 0}, {0, 0, 2}, 0, 1), "");
    EXPECT_EQ(validateCone({0, 0, 0}, {0, 0, 2}, 1, 1), "");  // a cylinder
    EXPECT_EQ(validateCone({0, 0, 0}, {0, 0, 2}, 0, 0),
              "base_radius and top_radius must not both be 0 (that is a line, not a cone)");
    EXPECT_EQ(validateCone({0, 0, 0}, {0, 0, 2}, -1, 1), "base_radius must be a finite number >= 0, got -1");
    EXPECT_EQ(validateCone({0, 0, 0}, {0, 0, 2}, 1, NAN), "top_radius must be a finite number >= 0, got nan");
    EXPECT_EQ(validateCone({0, 0, 0}, {0, 0, 2}, INFINITY, 1), "base_radius must be a finite number >= 0, got inf");
    EXPECT_EQ(validateCone({0, 0, 1}, {0, 0, 1}, 1, 0), "base and top must differ, both are (0, 0, 1)");
    EXPECT_EQ(validateCone({INFINITY, 0, 0}, {0, 0, 1}, 1, 0), "base must be a finite point, got (inf, 0, 0)");
}

TEST(Cone, Case24OccludedAgreesWithIntersect) {
    Rng rng(124);
    long bad = 0;
    for (int i = 0; i < 200; ++i) {
        std::optional<ScopedFlushDenormals> ftz;  // the last quarter with flush-to-zero
        if (i >= 150) ftz.emplace();
        const double distance = i % 2 ? 0.0 : 1e5;
        FrustumSpec spec = randomFrustumSpec(rng, distance, 0, 2);
        spec.caps = i % 4 != 0;
        if (i % 3 == 0) spec.r0 = 0;
        bad += agreement(makeCone(randomPlacement(rng, distance), spec), rng, 500);
    }
    EXPECT_EQ(bad, 0);
}

TEST(Cone, Case27Bounds) {
    Rng rng(127);
    BoxStats stats;
    for (int i = 0; i < 400; ++i) {
        FrustumSpec spec;
        spec.r0 = rng.logUniform(1e-3, 10);
        spec.r1 = i % 3 ? spec.r0 * rng.uniform(0, 3) : 0;
        spec.height = spec.r0 * rng.logUniform(1e-3, 1e3);
        const ConeSubject sub = makeCone(i % 4 ? randomPlacement(rng, i % 2 ? 0.0 : 1e5) : placements()[0], spec);
        if (!sub.invalid.empty()) continue;
        checkFrustumBox(sub.shape.bounds(), sub.base, sub.top, float(spec.r0), float(spec.r1), rng, 1250, stats);
    }
    expectBoxesTight("cone/27-bounds", stats);
}

}  // namespace
}  // namespace penumbra::test
