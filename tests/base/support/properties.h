// Property checks shared by the shape tests, each over seeded random rays (HARD_CASES numbers):
//   secondaryRays (#10, #11): from hits of random primary rays, rays spawned with
//     offsetRayOrigin(p, pError, n, w). Leaving a closed convex solid (w·n > 0) they must hit
//     nothing; going into it (w·n < 0) they must hit exactly once, from inside (the exit), and
//     then nothing. A disk, which has no inside, must never be hit again.
//   agreement (#24): intersect == occluded for random rays and random [tMin, tMax].
//   rimWatertight (#19); tRange (#13), invalidRays (#20, #21), scaledDirections (#22).
#pragma once

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>

#include "math/float_error.h"
#include "support/shape_check.h"
#include "support/subjects.h"

namespace penumbra::test {

struct SecondaryCounts {
    long outgoing = 0, outgoingHits = 0;
    long entering = 0, enteringMissed = 0, enteringNotInside = 0, enteringTwice = 0;
};

// A unit direction at random in the hemisphere around n; half of them within a log-uniform
// angle of 1e-7..1e-1 rad of the tangent plane, where offsets are tested hardest.
inline Vec3 hemisphereDirection(Rng& rng, const Vec3& n) {
    const Vec3d nd = normalize(Vec3d(n));
    Vec3d t = cross(nd, rng.direction());
    t = normalize(t);
    const double cosTheta = rng.uniform() < 0.5 ? std::sin(rng.logUniform(1e-7, 1e-1)) : rng.uniform();
    return Vec3(nd * cosTheta + t * std::sqrt(1 - cosTheta * cosTheta));
}

// A primary ray from outside (or, for `fromInside`, from an interior point) toward an interior
// or rim point of the subject, in world space.
template <class Subject>
Ray primaryRay(const Subject& sub, Rng& rng, bool fromInside) {
    const Vec3d target = rng.uniform() < 0.25 ? sub.rimPoint(rng) : sub.interiorPoint(rng);
    Vec3d o;
    if (fromInside)
        o = sub.interiorPoint(rng);
    else
        o = target - rng.direction() * (sub.size() * rng.uniform(2, 20));
    Ray r;
    r.o = sub.P.point(o);
    r.d = Vec3(normalize(Vec3d(sub.P.point(target)) - Vec3d(r.o)));
    return r;
}

template <class Subject>
void secondaryRays(const Subject& sub, Rng& rng, int primaries, int perHit, SecondaryCounts& c) {
    for (int i = 0; i < primaries; ++i) {
        const Ray primary = primaryRay(sub, rng, sub.closed() && i % 4 == 3);
        ShapeHit h;
        if (!sub.shape.intersect(primary, h)) continue;
        const ShapeSurface s = sub.shape.surface(primary, h);
        for (int j = 0; j < perHit; ++j) {
            const bool leave = j % 2 == 0;
            const Vec3 w = hemisphereDirection(rng, leave ? s.n : -s.n);
            Ray r;
            r.o = offsetRayOrigin(s.p, s.pError, s.n, w);
            r.d = w;
            ShapeHit h2;
            const bool hit = sub.shape.intersect(r, h2);
            if (leave || !sub.closed()) {
                ++c.outgoing;
                if (hit) ++c.outgoingHits;
                continue;
            }
            ++c.entering;
            if (!hit) {
                ++c.enteringMissed;
                continue;
            }
            if (!sub.shape.surface(r, h2).inside) ++c.enteringNotInside;
            Ray beyond = r;
            beyond.tMin = h2.t;
            ShapeHit h3;
            if (sub.shape.intersect(beyond, h3)) ++c.enteringTwice;
        }
    }
}

// Random rays near the subject with random [tMin, tMax]; returns the number of disagreements.
template <class Subject>
long agreement(const Subject& sub, Rng& rng, int count) {
    long bad = 0;
    for (int i = 0; i < count; ++i) {
        Ray r = primaryRay(sub, rng, i % 3 == 0);
        // Miss as often as hit: aim past the shape by up to its size.
        r.d = Vec3(normalize(Vec3d(r.d) + rng.direction() * rng.uniform(0, 0.5)));
        r.tMin = float(rng.uniform() < 0.5 ? 0.0 : rng.uniform(0, 10 * sub.size()));
        r.tMax = float(rng.uniform() < 0.5 ? INFINITY : r.tMin + rng.uniform(0, 20 * sub.size()));
        ShapeHit h;
        if (sub.shape.intersect(r, h) != sub.shape.occluded(r)) ++bad;
    }
    return bad;
}

// #9, #20 beyond the listed values: shapes of size 1e-30..1e18 anywhere within ±1e18, rays from
// anywhere within ±3e38 with direction lengths 1e-30..1e30. Whatever is hit or missed, intersect
// and occluded agree, a hit's t lies in (tMin, tMax) and its record is finite. Counts the rays
// tried, hit, and breaking one of these (bad).
struct ExtremeCounts {
    long rays = 0, hits = 0, bad = 0;
};
template <class Make>
ExtremeCounts extremeInputs(Make make, Rng& rng, int shapes, int raysPerShape) {
    ExtremeCounts c;
    for (int i = 0; i < shapes; ++i) {
        const double size = rng.logUniform(1e-30, 1e18);
        const double distance = rng.uniform() < 0.3 ? 0.0 : rng.logUniform(size, 1e18);
        const auto sub = make(randomPlacement(rng, distance), size);
        if (!sub.invalid.empty()) continue;
        for (int j = 0; j < raysPerShape; ++j) {
            Ray r;
            const double reach = j % 3 == 0 ? 3e38 : size * rng.logUniform(1, 1e6);
            r.o = Vec3(Vec3d(sub.P.point({0, 0, 0})) + rng.direction() * rng.uniform(0, reach));
            if (!isFinite(r.o)) continue;
            const Vec3d toward = normalize(Vec3d(sub.P.point(sub.interiorPoint(rng))) - Vec3d(r.o));
            r.d = Vec3((j % 2 ? toward : rng.direction()) * rng.logUniform(1e-30, 1e30));
            ShapeHit h;
            const bool hit = sub.shape.intersect(r, h);
            bool ok = hit == sub.shape.occluded(r);
            ++c.rays;
            c.hits += hit;
            if (hit) {
                const ShapeSurface s = sub.shape.surface(r, h);
                ok = ok && h.t > r.tMin && h.t < r.tMax && isFinite(h.ng) && std::isfinite(h.u) && std::isfinite(h.v) &&
                     isFinite(s.p) && isFinite(s.n) && isFinite(s.pError);
            }
            c.bad += !ok;
        }
    }
    return c;
}

// tMax just below / above the first hit, tMin just past it (far side), tMin past the far side.
template <class Subject>
void tRange(const Subject& sub, const Ray& ray, CaseLog& log) {
    const RefHit first = refIntersect(sub.ref, toRef(ray));
    ASSERT_TRUE(first.hit);
    RefRay past = toRef(ray);
    past.tMin = first.t;
    const RefHit second = refIntersect(sub.ref, past);
    const float t1 = float(first.t), margin = 64 * float(ulpAt(std::fmax(double(t1), sub.size())));
    Ray r = ray;
    r.tMax = t1 - margin;
    EXPECT_FALSE(checkRay(sub.shape, sub.ref, r, log).hit) << "tMax below the hit";
    r.tMax = t1 + margin;
    EXPECT_TRUE(checkRay(sub.shape, sub.ref, r, log).hit) << "tMax above the hit";
    r = ray;
    r.tMin = t1 + margin;
    const Checked far = checkRay(sub.shape, sub.ref, r, log);
    EXPECT_EQ(far.hit, second.hit) << "tMin past the first hit";
    if (second.hit) {
        r.tMin = float(second.t) + 64 * float(ulpAt(std::fmax(double(second.t), sub.size())));
        EXPECT_FALSE(checkRay(sub.shape, sub.ref, r, log).hit) << "tMin past the far side";
    }
}

// NaN / ±Inf in any component of origin or direction, NaN range, zero and denormal directions.
template <class Shape>
void invalidRays(const Shape& shape, const Ray& good) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    std::vector<Ray> bad;
    for (int i = 0; i < 3; ++i)
        for (const float x : {nan, inf, -inf}) {
            Ray r = good;
            r.o[i] = x;
            bad.push_back(r);
            r = good;
            r.d[i] = x;
            bad.push_back(r);
        }
    Ray r = good;
    r.tMin = nan;
    bad.push_back(r);
    r = good;
    r.tMax = nan;
    bad.push_back(r);
    r = good;
    r.d = {0, 0, 0};
    bad.push_back(r);
    r.d = {-0.0f, 0, -0.0f};
    bad.push_back(r);
    r.d = {FLT_MIN / 2, 0, 0};
    bad.push_back(r);
    r.d = {FLT_MIN / 4, -FLT_MIN / 8, 1e-45f};
    bad.push_back(r);
    for (const Ray& b : bad) {
        const ShapeHit sentinel{1.5f, Vec3(1, 2, 3), 0.5f, 0.5f};
        ShapeHit h = sentinel;
        EXPECT_FALSE(shape.intersect(b, h))
            << "o " << b.o.x << " " << b.o.y << " " << b.o.z << " d " << b.d.x << " " << b.d.y << " " << b.d.z;
        EXPECT_TRUE(sameBits(h, sentinel));
        EXPECT_FALSE(shape.occluded(b));
    }
}

// The same ray with its direction scaled by s: t scales as 1/s, the hit point stays.
template <class Subject>
void scaledDirections(const Subject& sub, const Ray& ray, CaseLog& log) {
    ShapeHit h;
    ASSERT_TRUE(sub.shape.intersect(ray, h));
    const ShapeSurface s = sub.shape.surface(ray, h);
    for (const float scale : {1e-3f, 1e3f, 0x1p-20f, 0x1p20f, 3.3e-7f, 7.7e6f}) {
        Ray r = ray;
        r.d = ray.d * scale;
        const Checked c = checkRay(sub.shape, sub.ref, r, log);
        ASSERT_TRUE(c.hit) << scale;
        // t·s is t up to the rounding of d·s (relative 2^-24 per component) and a few ulps.
        EXPECT_NEAR(double(c.h.t) * double(scale) / double(h.t), 1.0, 1e-6) << scale;
        const double unit = ulpAt(std::fmax(double(maxComponent(abs(s.p))), sub.size()));
        EXPECT_LE(double(length(c.s.p - s.p)), 8 * unit) << scale;
    }
}

// #19 for a closed solid: rays aimed at rim points from many directions into the solid, and
// sweeps across the rim in steps of Placement::unit. Every ray the reference says enters (outside
// the band) must hit, and every hit must be an entry followed by exactly one exit.
template <class Subject>
void rimWatertight(const Subject& sub, CaseLog& log, uint64_t seed) {
    Rng rng(seed);
    int leaks = 0, notOnce = 0;
    for (int i = 0; i < 400; ++i) {
        const Vec3d rim = sub.rimPoint(rng);
        const Vec3d d = normalize(sub.interiorPoint(rng) - rim);
        // Perpendicular to d, one in the meridian plane (across the rim) and one along the rim.
        const Vec3d across = normalize(cross(d, cross(Vec3d(rim.x, rim.y, 0), Vec3d(0, 0, 1)) + Vec3d(1e-9, 0, 0)));
        const Vec3d along = cross(d, across);
        for (const double k : i < 40 ? sweepOffsets() : std::vector<double>{0}) {
            const Vec3d o = rim - d * (3 * sub.size()) + (i % 2 ? across : along) * (k * sub.P.unit);
            const Ray r = sub.P.ray(o, d);
            const Checked c = checkRay(sub.shape, sub.ref, r, log);
            if (!c.hit) {
                leaks += !c.ambiguous && c.ref.hit;
                continue;
            }
            // Exactly once in, once out, then nothing.
            Ray beyond = r;
            beyond.tMin = c.h.t;
            ShapeHit exit, more;
            bool once = !c.s.inside && sub.shape.intersect(beyond, exit) && sub.shape.surface(beyond, exit).inside;
            if (once) {
                beyond.tMin = exit.t;
                once = !sub.shape.intersect(beyond, more);
            }
            notOnce += !once;
        }
    }
    EXPECT_EQ(leaks, 0);
    EXPECT_EQ(notOnce, 0);
}

}  // namespace penumbra::test
