// Test harness for the analytic shapes: placements (the canonical HARD_CASES setting, and the
// same moved 1e5 away onto an oblique axis), a per-case error log, and checkRay, which traces one
// ray through a shape and its binary128 reference and checks everything HARD_CASES.md asks of a
// single ray:
//   - intersect and occluded agree; a miss leaves the hit record untouched (#24, #13);
//   - hit/miss matches the reference unless the ray lies within the tangency band (8 ulps of the
//     problem's scale: the reference is re-run with the origin moved that far across the ray,
//     and with tMin/tMax moved that far, and any disagreement makes the ray "ambiguous");
//   - on a hit: t within tUlps ulps of the scale (divided by |cos θ|, the conditioning of a ray
//     meeting a surface at angle θ), the reprojected point within residualUlps ulps of
//     max(|p|, shape) from the true surface and within |pError|, the normal (ShapeSurface.n
//     and ShapeHit.ng) within normalRad of the true one, the point within tUlps·cond of the true
//     hit point, everything finite.
// Units of the log: t and residual in ulps (of the float spacing at the scale), normal in radians.
#pragma once

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "geometry/axial_solid.h"
#include "geometry/cone.h"
#include "geometry/cylinder.h"
#include "geometry/disk.h"
#include "geometry/sphere.h"
#include "support/reference.h"

namespace penumbra::test {

// Spacing of floats at magnitude |x| (the ulp of x's binade); FLT_MIN's spacing for tiny x.
double ulpAt(double x);
long double angleBetween(const Vec3T<long double>& a, const Vec3T<long double>& b);

// A rigid motion applied to canonical inputs in double, then rounded to float: the float
// values are the test's inputs, the reference works from them.
struct Placement {
    std::string name;
    double rot[3][3];
    Vec3d shift;
    float unit;  // ulp of the placed coordinates: the step of sweeps and bands

    Vec3 point(const Vec3d& p) const;
    Vec3 vector(const Vec3d& v) const;
    Ray ray(const Vec3d& o, const Vec3d& d, float tMin = 0, float tMax = INFINITY) const {
        Ray r;
        r.o = point(o);
        r.d = vector(d);
        r.tMin = tMin;
        r.tMax = tMax;
        return r;
    }
};
// Rotation by `angle` (radians) about `axis`, then the shift.
Placement makePlacement(const std::string& name, const Vec3d& axis, double angle, const Vec3d& shift);
const std::vector<Placement>& placements();  // [0] at the origin on the z axis, [1] far and oblique

struct Tolerance {
    double tUlps = 4;
    double residualUlps = 4;
    double normalRad = 1e-5;
    double bandUlps = 8;
};

// Worst errors of one case in one placement; report() prints one line and records properties.
struct CaseLog {
    std::string name;
    int rays = 0, hits = 0, ambiguous = 0;
    double maxTUlps = 0, maxResidualUlps = 0, maxNormalRad = 0, maxPointUlps = 0;
    double maxTOwnUlps = 0;  // t error in ulps of t itself (finer than the scale's far away)
    explicit CaseLog(std::string n) : name(std::move(n)) {}
    void report() const;
};

struct Checked {
    bool hit = false;
    bool ambiguous = false;  // within the band: either answer was accepted
    ShapeHit h{};
    ShapeSurface s{};
    RefHit ref;
    RefPart part = RefPart::None;  // what the shape says it hit
};

// The part a hit reports, read from v as axial_solid.h documents.
inline RefPart axialPartOf(const ShapeHit& h) {
    switch (partFromV(h.v)) {
        case AxialPart::BaseCap:
            return RefPart::BaseCap;
        case AxialPart::TopCap:
            return RefPart::TopCap;
        default:
            return RefPart::Side;
    }
}
inline RefPart partOf(const Cylinder&, const ShapeHit& h) { return axialPartOf(h); }
inline RefPart partOf(const Cone&, const ShapeHit& h) { return axialPartOf(h); }
inline RefPart partOf(const Sphere&, const ShapeHit&) { return RefPart::Side; }
inline RefPart partOf(const Disk&, const ShapeHit&) { return RefPart::Side; }

inline bool sameBits(const ShapeHit& a, const ShapeHit& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The reference re-run for rays moved `band` across the ray and for tMin/tMax moved by band:
// true when any of them disagrees with `centre` on hit/miss; `partDiffers` when a part differs.
template <class Ref>
bool inBand(const Ref& ref, const RefRay& ray, const RefHit& centre, Real band, bool& partDiffers) {
    const V3 dHat = normalizeR(ray.d);
    const V3 e = absR(dHat.x) < Real(0.5) ? V3(1, 0, 0) : V3(0, 1, 0);
    const V3 u1 = normalizeR(cross(dHat, e)), u2 = cross(dHat, u1);
    bool differs = false;
    partDiffers = false;
    auto probe = [&](const RefRay& r) {
        const RefHit h = refIntersect(ref, r);
        if (h.hit != centre.hit)
            differs = true;
        else if (h.hit && h.part != centre.part)
            partDiffers = true;
    };
    for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j)
            if (i || j) {
                RefRay r = ray;
                r.o = ray.o + (u1 * Real(i) + u2 * Real(j)) * band;
                probe(r);
            }
    const Real dt = band / lengthR(ray.d);
    for (int s = -1; s <= 1; s += 2) {
        RefRay r = ray;
        r.tMin = ray.tMin + dt * s;
        r.tMax = ray.tMax - dt * s;
        probe(r);
    }
    partDiffers = partDiffers || differs;
    return differs;
}

template <class Shape, class Ref>
Checked checkRay(const Shape& shape, const Ref& ref, const Ray& ray, CaseLog& log, const Tolerance& tol = {}) {
    Checked out;
    const ShapeHit sentinel{12345.0f, Vec3(7, 8, 9), 0.25f, 0.75f};
    out.h = sentinel;
    out.hit = shape.intersect(ray, out.h);
    EXPECT_EQ(out.hit, shape.occluded(ray)) << "intersect and occluded disagree";
    if (!out.hit) {
        EXPECT_TRUE(sameBits(out.h, sentinel)) << "a miss wrote the hit record";
    }
    ++log.rays;

    const RefRay rr = toRef(ray);
    const bool rayFinite = isFinite(ray.o) && isFinite(ray.d) && maxComponent(abs(ray.d)) >= FLT_MIN;
    if (rayFinite) out.ref = refIntersect(ref, rr);
    // The problem's scale: the largest coordinate of ray origin, shape and true hit point.
    double scale = std::fmax(double(maxComponent(abs(ray.o))), double(refScale(ref)));
    if (out.ref.hit) scale = std::fmax(scale, double(maxComponent(abs(toLD(out.ref.p)))));
    const Real unit = ulpAt(scale);
    bool partAmbiguous = false;
    if (rayFinite) out.ambiguous = inBand(ref, rr, out.ref, unit * Real(tol.bandUlps), partAmbiguous);
    // At a cone's apex (normal undefined) side and zero-radius cap are the same point.
    if (out.ref.hit && !(dot(out.ref.n, out.ref.n) > 0)) partAmbiguous = true;
    if (out.ambiguous) ++log.ambiguous;
    if (!out.ambiguous) {
        EXPECT_EQ(out.hit, out.ref.hit) << "hit/miss differs from the reference";
    }
    if (!out.hit) return out;

    ++log.hits;
    out.part = partOf(shape, out.h);
    out.s = shape.surface(ray, out.h);
    const ShapeSurface& s = out.s;
    EXPECT_TRUE(std::isfinite(out.h.t) && isFinite(out.h.ng) && std::isfinite(out.h.u) && std::isfinite(out.h.v));
    EXPECT_TRUE(isFinite(s.p) && isFinite(s.pError) && isFinite(s.n) && isFinite(s.dpdu) && isFinite(s.dpdv));
    EXPECT_NEAR(length(s.n), 1.0f, 1e-6f);
    EXPECT_TRUE(out.h.t > ray.tMin && out.h.t < ray.tMax);
    EXPECT_TRUE(s.u >= 0 && s.u < 1) << s.u;

    // Residual: distance of the reprojected point from the true surface.
    const V3 p = toV3(s.p);
    const Real dist = refDistance(ref, p);
    const double resUlps = double(dist) / ulpAt(std::fmax(double(maxComponent(abs(s.p))), double(refScale(ref))));
    log.maxResidualUlps = std::fmax(log.maxResidualUlps, resUlps);
    EXPECT_LE(resUlps, tol.residualUlps) << "hit point off the surface";
    // The true surface must lie within p's error box, or offsetRayOrigin could start below it.
    EXPECT_LE(double(dist), double(length(s.pError))) << "pError does not cover the residual";

    if (out.ambiguous || !out.ref.hit) return out;
    const V3 nRef = partAmbiguous ? refNormal(ref, out.part, out.ref.p) : out.ref.n;
    const long double cosTheta = std::fabs((long double)dot(normalizeR(rr.d), nRef));
    const double tUlps = double(absR(Real(out.h.t) - out.ref.t) * lengthR(rr.d)) / double(unit);
    const double cond = 1 / std::fmax(double(cosTheta), 1e-3);
    log.maxTUlps = std::fmax(log.maxTUlps, tUlps);
    log.maxTOwnUlps = std::fmax(log.maxTOwnUlps, double(absR(Real(out.h.t) - out.ref.t)) / ulpAt(double(out.ref.t)));
    EXPECT_LE(tUlps, tol.tUlps * cond) << "t = " << out.h.t << ", reference " << (long double)out.ref.t;
    // The point rebuilt from (u, v) is where the ray meets the surface.
    const double offUlps = double(lengthR(p - out.ref.p)) / double(unit);
    log.maxPointUlps = std::fmax(log.maxPointUlps, offUlps);
    // Next to a rim the point is moved up to a few ulps inward (ShapeFrame::edgeMargin).
    EXPECT_LE(offUlps, tol.tUlps * cond + (partAmbiguous ? 8 : 0)) << "hit point away from the reference hit point";
    if (!partAmbiguous) {
        EXPECT_EQ(int(out.part), int(out.ref.part)) << "wrong part";
    }
    if (dot(nRef, nRef) > 0) {  // undefined at a cone's apex
        const long double angle = angleBetween(Vec3T<long double>(s.n), toLD(nRef));
        const long double angleNg = angleBetween(Vec3T<long double>(out.h.ng), toLD(nRef));
        log.maxNormalRad = std::fmax(log.maxNormalRad, double(std::fmax(angle, angleNg)));
        EXPECT_LE(angle, tol.normalRad) << "surface normal";
        EXPECT_LE(angleNg, tol.normalRad) << "hit normal";
    }
    return out;
}

// Seeded random numbers for the property tests.
struct Rng {
    std::mt19937_64 engine;
    explicit Rng(uint64_t seed) : engine(seed) {}
    double uniform(double lo = 0, double hi = 1) { return std::uniform_real_distribution<double>(lo, hi)(engine); }
    double logUniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
    Vec3d direction();  // uniform on the unit sphere
};

}  // namespace penumbra::test
