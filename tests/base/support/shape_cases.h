// Case bodies shared by the shape tests (cylinder_test, cone_test, sphere_test, disk_test): the
// rays, seeds, counts and bounds those tests ran, written once, with the subject, its maker and
// the log label as parameters. Each TEST still exists in its own file and calls these.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

#include "core/fpu.h"
#include "support/bounds_check.h"
#include "support/properties.h"
#include "support/subjects.h"

namespace penumbra::test {

// The placement of #8/#9: far-oblique (placements()[1], 1e5 away) with its shift scaled by
// `distance` (1: 1e5, 10: 1e6), and the log name of that distance.
inline Placement farOblique(double distance) {
    Placement P = placements()[1];
    P.shift = P.shift * distance;
    return P;
}
inline const char* farName(double distance) { return distance > 1 ? "1e6" : "1e5"; }

// #8 and #9: camera at the world origin, shape far away. 500 targets (Rng(8)) given by
// target(sub, i, rng) in canonical space; rays from (0,0,0) toward each with |d| scaled by 1,
// 1e-18 and 1e18 (|d|² beyond float's range either way). Outside the band no ray may miss, and a
// hit's t is within 1e-6 (relative) of the reference's. Reports the log afterwards.
template <class Subject, class Target>
void farAndHugeTRays(const Subject& sub, CaseLog& log, Target target) {
    Rng rng(8);
    int misses = 0;
    for (int i = 0; i < 500; ++i) {
        const Vec3 aim = sub.P.point(target(sub, i, rng));
        for (const float scale : {1.0f, 1e-18f, 1e18f}) {
            Ray r;
            r.o = {0, 0, 0};
            r.d = Vec3(normalize(Vec3d(aim))) * scale;
            const Checked c = checkRay(sub.shape, sub.ref, r, log);
            misses += !c.hit && !c.ambiguous;  // 1e6 away, the band is 0.5 wide
            if (c.hit) {
                EXPECT_LE(std::fabs(double(c.h.t) / double(c.ref.t) - 1), 1e-6);
            }
        }
    }
    EXPECT_EQ(misses, 0);
    log.report();
}

// #8 and #9 for a subject make(P) at 1e5 and 1e6, aimed at its interior points: logs
// "<label>/1e5" and "<label>/1e6".
template <class Make>
void checkFarAndHugeT(const std::string& label, Make make) {
    for (const double distance : {1.0, 10.0}) {
        const auto sub = make(farOblique(distance));
        CaseLog log(label + "/" + farName(distance));
        farAndHugeTRays(sub, log, [](const auto& s, int, Rng& rng) { return s.interiorPoint(rng); });
    }
}

// #10 and #11 over `shapes` random subjects, seeded with `seed`: subject(rng, distance, i) with
// distance 0 for odd i and log-uniform in 1..1e5 for even i, the last tenth under flush-to-zero
// as Embree's threads run; secondaryRays with `primaries` primaries and `perHit` rays each.
template <class Make>
SecondaryCounts randomSecondaryRays(uint64_t seed, int shapes, int primaries, int perHit, Make subject) {
    Rng rng(seed);
    SecondaryCounts counts;
    for (int i = 0; i < shapes; ++i) {
        std::optional<ScopedFlushDenormals> ftz;  // the last tenth as Embree's threads run
        if (i >= shapes / 10 * 9) ftz.emplace();
        const double distance = i % 2 ? 0.0 : rng.logUniform(1, 1e5);
        secondaryRays(subject(rng, distance, i), rng, primaries, perHit, counts);
    }
    return counts;
}

// #10 and #11 for a closed solid: prints the "[ metric ] <label> outgoing ..." line (with `extra`
// before its end) and expects at least minOutgoing secondaries, none of them hitting wrongly.
inline void expectClosedSecondaries(const char* label, const SecondaryCounts& counts, long minOutgoing,
                                    const char* extra = "") {
    std::printf(
        "[ metric   ] %s outgoing %ld (self-hits %ld), entering %ld (missed %ld, not from inside %ld, twice %ld)%s\n",
        label, counts.outgoing, counts.outgoingHits, counts.entering, counts.enteringMissed, counts.enteringNotInside,
        counts.enteringTwice, extra);
    EXPECT_GE(counts.outgoing, minOutgoing);
    EXPECT_EQ(counts.outgoingHits, 0);
    EXPECT_EQ(counts.enteringMissed, 0);
    EXPECT_EQ(counts.enteringNotInside, 0);
    EXPECT_EQ(counts.enteringTwice, 0);
}

// #18, the needle (radius ~1e-4, height 1 on the z axis): 300 pairs of rays (Rng(18)), across the
// needle and at shallow angles (1e-3 .. 0.1 rad) to its axis, each held to the reference.
template <class Subject>
void needleRays(const Subject& sub, CaseLog& log) {
    Rng rng(18);
    for (int i = 0; i < 300; ++i) {
        const double z = rng.uniform(0.05, 0.95), y = rng.uniform(-1.2e-4, 1.2e-4);
        checkRay(sub.shape, sub.ref, sub.P.ray({-1, y, z}, {1, 0, 0}), log);
        const double a = rng.logUniform(1e-3, 0.1), b = rng.uniform(-1.5e-4, 1.5e-4);
        checkRay(sub.shape, sub.ref,
                 sub.P.ray({-0.5 * std::sin(a), b, 0.5 - 0.5 * std::cos(a)}, {std::sin(a), 0, std::cos(a)}), log);
    }
}

// #18, the coin (radius ~1, height 1e-4): 300 pairs of rays (Rng(181)), shallow hits on the faces
// at x in (-xMax, xMax), and rays at the thin side (the rim band), each held to the reference.
// Returns how many of the latter hit the side.
template <class Subject>
int coinRays(const Subject& sub, CaseLog& log, double xMax) {
    Rng rng(181);
    int rimHits = 0;
    for (int i = 0; i < 300; ++i) {
        const double a = rng.logUniform(1e-3, 0.1), x = rng.uniform(-xMax, xMax);
        checkRay(sub.shape, sub.ref,
                 sub.P.ray({x - 2 * std::cos(a), 0.1, 5e-5 + 2 * std::sin(a)}, {std::cos(a), 0, -std::sin(a)}), log);
        const double z = rng.uniform(1e-6, 1e-4 - 1e-6), phi = rng.uniform(0, 2 * M_PI);
        const Vec3d radial(std::cos(phi), std::sin(phi), 0);
        const Checked side = checkRay(sub.shape, sub.ref, sub.P.ray(radial * 3 + Vec3d(0, 0, z), -radial), log);
        rimHits += side.hit && side.part == RefPart::Side;
    }
    return rimHits;
}

// #9 and #20: prints "[ metric ] <label>: rays, hits, bad" for extremeInputs' counts and expects
// more than a tenth of the rays to hit and none to break the rules.
inline void expectExtremeClean(const char* label, const ExtremeCounts& c) {
    std::printf("[ metric   ] %s: %ld rays, %ld hits, %ld bad\n", label, c.rays, c.hits, c.bad);
    EXPECT_GT(c.hits, c.rays / 10);
    EXPECT_EQ(c.bad, 0);
}

// #20 and #21: body() once as is and once under flush-to-zero / denormals-are-zero, as Embree's
// threads run.
template <class Body>
void withAndWithoutFlush(Body body) {
    for (const bool flush : {false, true}) {
        std::optional<ScopedFlushDenormals> ftz;
        if (flush) ftz.emplace();
        body();
    }
}

// #27: prints "[ metric ] <label> samples ..." for the box statistics and expects every sampled
// surface point inside its box and every box tight.
inline void expectBoxesTight(const char* label, const BoxStats& stats) {
    std::printf("[ metric   ] %s samples %ld outside %ld loose %ld, excess <= %.2e of extent, %.2f ulp\n", label,
                stats.samples, stats.outside, stats.loose, stats.maxExcessFraction, stats.maxExcessUlps);
    EXPECT_EQ(stats.outside, 0);
    EXPECT_EQ(stats.loose, 0);
}

}  // namespace penumbra::test
