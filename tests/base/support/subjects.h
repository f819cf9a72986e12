// Test subjects: a shape under test together with its binary128 reference, both built from the
// same float inputs, which come from a canonical description moved by a Placement. Canonical
// frustum (cylinder, cone): base (0,0,0), top (0,0,height), radius r0 at the base and r1 at the
// top, as in HARD_CASES.md. Canonical sphere and disk: centred at the origin, disk normal +z.
// The samplers return canonical points (double); P.point() turns them into float inputs.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "geometry/cone.h"
#include "geometry/cylinder.h"
#include "geometry/disk.h"
#include "geometry/sphere.h"
#include "support/reference.h"
#include "support/shape_check.h"

namespace penumbra::test {

// A random rotation, and a shift of length `distance` in a random direction.
Placement randomPlacement(Rng& rng, double distance);

// P adjusted to the float inputs it produced: origin at the float point `origin`, z along the
// float axis (origin→end), x as close to P's as that allows. Rays built with it are parallel to
// the float axis to 1e-7 rad (P itself, 1e5 away, tilts a length-2 axis by up to 1e-3), which is
// what cases such as "parallel to the axis, on the surface" need to stay what they say.
Placement alignedTo(const Placement& P, const Vec3& origin, const Vec3& end);

struct FrustumSpec {
    double r0 = 1, r1 = 1, height = 2;
    bool caps = true;
};

// A random frustum for property tests `distance` from the origin: radius 1e-3..10, height
// 1e-3..1e3 times that, r1/r0 in `taper` (both 1: a cylinder). Scaled up where needed so that
// its smallest dimension spans 2^12 float spacings at that distance: a coin thinner than its
// coordinates' ulp is not a shape but rounding noise (offsets alone would cross it).
FrustumSpec randomFrustumSpec(Rng& rng, double distance, double taperLo = 1, double taperHi = 1);

template <class Shape>
struct FrustumSubject {
    Shape shape;
    RefFrustum ref;
    Placement P;
    FrustumSpec spec;
    Vec3 base, top;       // the float inputs
    std::string invalid;  // validate*'s message: the float inputs are not a shape (e.g. base == top)

    double radiusAt(double z) const { return spec.r0 + (spec.r1 - spec.r0) * z / spec.height; }
    double size() const { return std::fmax(spec.height, std::fmax(spec.r0, spec.r1)); }
    bool closed() const { return spec.caps; }
    // A point strictly inside the solid.
    Vec3d interiorPoint(Rng& rng) const {
        const double z = spec.height * rng.uniform(0.01, 0.99);
        const double rho = radiusAt(z) * 0.98 * std::sqrt(rng.uniform());
        const double phi = rng.uniform(0, 2 * M_PI);
        return {rho * std::cos(phi), rho * std::sin(phi), z};
    }
    // A point on one of the two rims (either one with a positive radius).
    Vec3d rimPoint(Rng& rng) const {
        bool top = rng.uniform() < 0.5;
        if (spec.r0 == 0) top = true;
        if (spec.r1 == 0) top = false;
        const double r = top ? spec.r1 : spec.r0, phi = rng.uniform(0, 2 * M_PI);
        return {r * std::cos(phi), r * std::sin(phi), top ? spec.height : 0.0};
    }
};
using CylinderSubject = FrustumSubject<Cylinder>;
using ConeSubject = FrustumSubject<Cone>;

inline CylinderSubject makeCylinder(const Placement& P, const FrustumSpec& spec = {}) {
    CylinderSubject s;
    s.P = P;
    s.spec = spec;
    s.spec.r1 = spec.r0;
    s.base = P.point({0, 0, 0});
    s.top = P.point({0, 0, spec.height});
    s.invalid = validateCylinder(s.base, s.top, float(spec.r0));
    s.shape = Cylinder::make(s.base, s.top, float(spec.r0), spec.caps);
    s.P = alignedTo(P, s.base, s.top);
    s.ref = refFrustum(s.base, s.top, float(spec.r0), float(spec.r0), spec.caps);
    return s;
}

inline ConeSubject makeCone(const Placement& P, const FrustumSpec& spec) {
    ConeSubject s;
    s.P = P;
    s.spec = spec;
    s.base = P.point({0, 0, 0});
    s.top = P.point({0, 0, spec.height});
    s.invalid = validateCone(s.base, s.top, float(spec.r0), float(spec.r1));
    s.shape = Cone::make(s.base, s.top, float(spec.r0), float(spec.r1), spec.caps);
    s.P = alignedTo(P, s.base, s.top);
    s.ref = refFrustum(s.base, s.top, float(spec.r0), float(spec.r1), spec.caps);
    return s;
}

struct SphereSubject {
    Sphere shape;
    RefSphere ref;
    Placement P;
    double radius = 1;
    Vec3 centre;
    std::string invalid;

    double size() const { return radius; }
    bool closed() const { return true; }
    Vec3d interiorPoint(Rng& rng) const { return rng.direction() * (radius * 0.98 * std::cbrt(rng.uniform())); }
    Vec3d rimPoint(Rng& rng) const { return rng.direction() * radius; }  // a sphere has no rim: its silhouette
};

inline SphereSubject makeSphere(const Placement& P, double radius = 1) {
    SphereSubject s;
    s.P = P;
    s.radius = radius;
    s.centre = P.point({0, 0, 0});
    s.invalid = validateSphere(s.centre, float(radius));
    s.shape = Sphere::make(s.centre, float(radius));
    s.P.shift = Vec3d(s.centre);
    s.ref = refSphere(s.centre, float(radius));
    return s;
}

struct DiskSubject {
    Disk shape;
    RefDisk ref;
    Placement P;
    double radius = 1;
    Vec3 centre, normal;
    std::string invalid;

    double size() const { return radius; }
    bool closed() const { return false; }
    Vec3d interiorPoint(Rng& rng) const {  // on the disk, away from the rim
        const double rho = radius * 0.98 * std::sqrt(rng.uniform()), phi = rng.uniform(0, 2 * M_PI);
        return {rho * std::cos(phi), rho * std::sin(phi), 0};
    }
    Vec3d rimPoint(Rng& rng) const {
        const double phi = rng.uniform(0, 2 * M_PI);
        return {radius * std::cos(phi), radius * std::sin(phi), 0};
    }
};

inline DiskSubject makeDisk(const Placement& P, double radius = 1) {
    DiskSubject s;
    s.P = P;
    s.radius = radius;
    s.centre = P.point({0, 0, 0});
    s.normal = P.vector({0, 0, 1});
    s.invalid = validateDisk(s.centre, s.normal, float(radius));
    s.shape = Disk::make(s.centre, s.normal, float(radius));
    s.P = alignedTo(P, s.centre, s.centre + s.normal);
    s.ref = refDisk(s.centre, s.normal, float(radius));
    return s;
}

}  // namespace penumbra::test

namespace penumbra::test {

// Runs body(subject, log) once per placement (by default: origin, far-oblique) with a log named
// "<label>/<placement>", which it reports afterwards. A placement whose float inputs are no
// longer a valid shape (a 1e-4 coin 1e5 from the origin: base and top round to one point) is
// reported and skipped; the validator must have said so.
template <class Make, class Body>
void forPlacements(const std::string& label, Make make, Body body, const std::vector<Placement>& where = placements()) {
    for (const Placement& P : where) {
        SCOPED_TRACE(P.name);
        const auto sub = make(P);
        if (!sub.invalid.empty()) {
            std::printf("[ metric   ] %s/%s skipped: %s\n", label.c_str(), P.name.c_str(), sub.invalid.c_str());
            continue;
        }
        CaseLog log(label + "/" + P.name);
        body(sub, log);
        log.report();
    }
}

// origin, 10 from it (oblique), 1e5 (far-oblique): for thin shapes whose features the far
// placement cannot resolve.
std::vector<Placement> placementsWithNear();

// Offsets for sweeps across a tangency or a rim, in units of Placement::unit.
inline std::vector<double> sweepOffsets() {
    std::vector<double> k = {0};
    for (int i = 1; i <= 16; ++i) k.insert(k.end(), {double(i), -double(i)});
    for (double i : {24, 32, 48, 64, 128, 256, 1024, 4096}) k.insert(k.end(), {i, -i});
    return k;
}

}  // namespace penumbra::test
