// The hard-case report (shared/HARD_CASES.md): our analytic intersectors (renderer/geometry) and
// the textbook float formulas side by side, both against the binary128 ground truth of
// tests/base/support/reference.h. Prints markdown on stdout (tools/hardcase_report.sh adds the
// page header and writes tools/reports/hardcases.md); per-group timings go to stderr.
//
// Each row is one group of hard cases for one shape in one placement: "origin" (the canonical
// shape at the origin on the z axis) or "far-oblique" (moved 1e5 away onto an oblique axis), the
// placements of the unit tests (support/shape_check.h). Rays are built in double from canonical
// descriptions and rounded to float, and the reference works from those floats, so what is
// measured is each intersector's own error, not input rounding. Seeds are fixed (FNV-1a of the
// row's name), so a build gives the same figures every run, timings aside. Each row also times
// both intersectors on its primary rays (ns/ray). The columns (printLegend() says it for the page):
//   t err     max |t − t_ref|·|d|·max(|cos θ|, 1e-3) in ulps of the problem scale (the largest
//             coordinate of ray origin, shape and true hit point), over the hits where both the
//             intersector and the reference hit, outside the band. The cos θ factor is the
//             conditioning of a ray meeting a surface at angle θ, the allowance the unit tests
//             make (tUlps·cond): without it every maximum would be a near-grazing ray whose t no
//             algorithm can pin down.
//   residual  max distance of the returned hit point from the true surface, in ulps of
//             max(|p|, shape); ours: ShapeSurface::p (reprojected), the textbook's: o + t·d.
//   wrong     hit/miss disagreements with the reference outside the tangency band (8 ulps of the
//             scale: the reference re-run with the ray moved that far across itself and with its
//             tMin/tMax moved that far, support/shape_check.h inBand), as a count and per million.
//   bad       hits with a non-finite t, point or normal, or a normal off unit length by > 1e-5.
//   self      outgoing secondary rays (leaving the convex solid, or either side of the disk) that
//             hit the shape again, per million. Ours start at offsetRayOrigin(p, pError, n, w); the
//             textbook's at its own o + t·d with the common "t > 1e-4" epsilon.
//   refr      entering (refracted) secondary rays without exactly one exit, per million (ours:
//             the exit must say `inside`; both: nothing beyond the exit).
//   leaks     rays aimed at rim points that the reference says enter the solid but that get no
//             hit or an odd number of crossings (traced on with tMin = the last hit), per million
//             of the rays the reference says enter; only outside the band.
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

#include "math/float_error.h"
#include "support/properties.h"
#include "support/subjects.h"

namespace penumbra {
namespace {

using test::Placement;
using test::Real;
using test::RefHit;
using test::Rng;

// ---------------------------------------------------------------------------------------------
// The textbook float intersectors: world space, no local frame, no reprojection. The side is
// (x − m)⊥² = r(s)² expanded into a·t² + b·t + c with r(s) = r0 + κ·s along the unit float axis,
// D = b² − 4ac in float, t = (−b ± √D)/2a, each root kept if 0 <= s <= H; caps are plane
// intersections with a radius test on the point o + t·d; normals come from the hit point.

struct TextbookHit {
    bool hit = false;
    float t = INFINITY;
    int part = 0;  // frustum: 0 side, 1 base cap, 2 top cap
    Vec3 p, n;
};

struct TextbookFrustum {
    Vec3 base, axis;  // axis: unit
    float height, r0, r1, kappa;
    bool caps;
};
struct TextbookSphere {
    Vec3 c;
    float r;
};
struct TextbookDisk {
    Vec3 c, n;  // n: unit
    float r;
};

template <class S>
TextbookFrustum textbookOf(const test::FrustumSubject<S>& s) {
    const Vec3 e = s.top - s.base;
    const float h = length(e);
    const float r0 = float(s.spec.r0), r1 = float(s.spec.r1);
    return {s.base, e / h, h, r0, r1, (r1 - r0) / h, s.spec.caps};
}
TextbookSphere textbookOf(const test::SphereSubject& s) { return {s.centre, float(s.radius)}; }
TextbookDisk textbookOf(const test::DiskSubject& s) { return {s.centre, normalize(s.normal), float(s.radius)}; }

// Keeps the closest of the candidate roots inside (tMin, tMax).
void consider(TextbookHit& h, const Ray& ray, float t, int part = 0) {
    if (t > ray.tMin && t < ray.tMax && t < h.t) {
        h.hit = true;
        h.t = t;
        h.part = part;
    }
}

TextbookHit textbookIntersect(const TextbookFrustum& k, const Ray& ray) {
    const Vec3 w = ray.o - k.base;
    const float s0 = dot(w, k.axis), ds = dot(ray.d, k.axis);
    const Vec3 wp = w - k.axis * s0, dp = ray.d - k.axis * ds;
    const float h0 = k.r0 + k.kappa * s0;
    const float a = dot(dp, dp) - k.kappa * k.kappa * ds * ds;
    const float b = 2 * (dot(wp, dp) - k.kappa * h0 * ds);
    const float c = dot(wp, wp) - h0 * h0;
    const float disc = b * b - 4 * a * c;
    TextbookHit h;
    if (disc >= 0) {
        const float sq = std::sqrt(disc);
        for (const float t : {(-b - sq) / (2 * a), (-b + sq) / (2 * a)}) {
            const float s = s0 + t * ds;
            if (s >= 0 && s <= k.height) consider(h, ray, t);
        }
    }
    if (k.caps)
        for (const int cap : {1, 2}) {
            const float sCap = cap == 2 ? k.height : 0, r = cap == 2 ? k.r1 : k.r0;
            const float t = (sCap - s0) / ds;
            const Vec3 q = ray.o + ray.d * t - (k.base + k.axis * sCap);
            if (dot(q, q) <= r * r) consider(h, ray, t, cap);
        }
    if (!h.hit) return h;
    h.p = ray.o + ray.d * h.t;
    if (h.part == 0) {
        const Vec3 q = h.p - k.base;
        const Vec3 radial = q - k.axis * dot(q, k.axis);
        h.n = normalize(normalize(radial) - k.axis * k.kappa);  // NaN at a cone's apex
    } else {
        h.n = h.part == 2 ? k.axis : -k.axis;
    }
    return h;
}

TextbookHit textbookIntersect(const TextbookSphere& s, const Ray& ray) {
    const Vec3 w = ray.o - s.c;
    const float a = dot(ray.d, ray.d), b = 2 * dot(w, ray.d), c = dot(w, w) - s.r * s.r;
    const float disc = b * b - 4 * a * c;
    TextbookHit h;
    if (disc >= 0) {
        const float sq = std::sqrt(disc);
        consider(h, ray, (-b - sq) / (2 * a));
        consider(h, ray, (-b + sq) / (2 * a));
    }
    if (!h.hit) return h;
    h.p = ray.o + ray.d * h.t;
    h.n = normalize(h.p - s.c);
    return h;
}

TextbookHit textbookIntersect(const TextbookDisk& s, const Ray& ray) {
    TextbookHit h;
    const float t = dot(s.c - ray.o, s.n) / dot(ray.d, s.n);
    const Vec3 q = ray.o + ray.d * t - s.c;
    if (dot(q, q) <= s.r * s.r) consider(h, ray, t);
    if (!h.hit) return h;
    h.p = ray.o + ray.d * h.t;
    h.n = s.n;
    return h;
}

// ---------------------------------------------------------------------------------------------
// One table row: the two intersectors' worst errors and counts over one group of rays.

struct Stats {
    double maxT = 0, maxResidual = 0;
    long wrong = 0, bad = 0;
    long outgoing = 0, selfHits = 0, entering = 0, refractFails = 0;
    long leaks = 0;
};

struct Row {
    std::string group, shape, placement, skipped;
    long rays = 0, shouldEnter = 0;
    Stats ours, textbook;
    double oursNs = 0, oursIntersectNs = 0, textbookNs = 0;  // per primary ray
    bool secondary = false, rim = false;
    std::vector<Ray> primaries;  // kept for the timing pass
};

long gOccludedDisagrees = 0, gRaysTraced = 0;  // HARD_CASES #24, over every primary ray of the report

template <class T> struct IsFrustum : std::false_type {};
template <class S> struct IsFrustum<test::FrustumSubject<S>> : std::true_type {};

bool rayIsFinite(const Ray& r) { return isFinite(r.o) && isFinite(r.d) && maxComponent(abs(r.d)) >= FLT_MIN; }

// Both intersectors' answers for one primary ray, scored into the row against the reference.
struct Traced {
    bool ours = false;
    ShapeSurface s{};
    TextbookHit textbook;
    RefHit ref;
    double unit = 0;  // ulp of the problem scale
};

template <class Sub, class Tb>
Traced trace(const Sub& sub, const Tb& tb, const Ray& ray, Row& row) {
    Traced out;
    ++row.rays;
    row.primaries.push_back(ray);
    ++gRaysTraced;
    ShapeHit h{};
    out.ours = sub.shape.intersect(ray, h);
    gOccludedDisagrees += out.ours != sub.shape.occluded(ray);
    if (out.ours) out.s = sub.shape.surface(ray, h);
    out.textbook = textbookIntersect(tb, ray);

    const bool finite = rayIsFinite(ray);
    const test::RefRay rr = test::toRef(ray);
    if (finite) out.ref = refIntersect(sub.ref, rr);
    const double shapeScale = double(refScale(sub.ref));
    double scale = std::fmax(double(maxComponent(abs(ray.o))), shapeScale);
    if (out.ref.hit) scale = std::fmax(scale, double(maxComponent(abs(test::toLD(out.ref.p)))));
    const double unit = out.unit = test::ulpAt(scale);
    // The band costs ten reference intersections: decided only for rays that would change a figure.
    int band = -1;
    auto banded = [&] {
        bool partDiffers;
        if (band < 0)
            band = finite && test::inBand(sub.ref, rr, out.ref, Real(unit * test::Tolerance{}.bandUlps), partDiffers);
        return band == 1;
    };
    double cosTheta = 1e-3;
    if (out.ref.hit && dot(out.ref.n, out.ref.n) > 0)
        cosTheta = std::fmax(cosTheta, std::fabs(double(dot(test::normalizeR(rr.d), out.ref.n))));

    auto score = [&](Stats& st, bool hit, float t, const Vec3& p, const Vec3& n) {
        if (hit && !(std::isfinite(t) && isFinite(p) && isFinite(n) && std::fabs(length(n) - 1) <= 1e-5f)) ++st.bad;
        if (hit != out.ref.hit && !banded()) {
            ++st.wrong;  // a false hit has no t error or residual worth the name
            return;
        }
        if (!hit || !isFinite(p)) return;
        // The distance to the true hit point bounds the residual from above and is far cheaper than
        // refDistance: the exact residual is needed only where that bound could raise the maximum.
        const double residualUnit = test::ulpAt(std::fmax(double(maxComponent(abs(p))), shapeScale));
        const Real bound = st.maxResidual * residualUnit;
        const test::V3 fromRef = test::toV3(p) - out.ref.p;
        if (!out.ref.hit || dot(fromRef, fromRef) > bound * bound)
            st.maxResidual = std::fmax(st.maxResidual, double(refDistance(sub.ref, test::toV3(p))) / residualUnit);
        if (!out.ref.hit) return;
        const double tErr = double(test::absR(Real(t) - out.ref.t) * test::lengthR(rr.d)) * cosTheta / unit;
        if (tErr > st.maxT && !banded()) st.maxT = tErr;
    };
    score(row.ours, out.ours, h.t, out.s.p, out.s.n);
    score(row.textbook, out.textbook.hit, out.textbook.t, out.textbook.p, out.textbook.n);
    return out;
}

// Boundary crossings along the ray, each found from the last with tMin = its t (at most 5).
template <class Shape>
int oursCrossings(const Shape& shape, Ray r) {
    int n = 0;
    ShapeHit h;
    while (n < 5 && shape.intersect(r, h)) r.tMin = h.t, ++n;
    return n;
}
template <class Tb>
int textbookCrossings(const Tb& tb, Ray r) {
    int n = 0;
    for (TextbookHit h; n < 5 && (h = textbookIntersect(tb, r)).hit;) r.tMin = h.t, ++n;
    return n;
}

// A primary ray aimed at the rim (HARD_CASES #19): traced, and for the rays the reference says
// enter, the crossings counted on both sides.
template <class Sub, class Tb>
void traceRim(const Sub& sub, const Tb& tb, const Ray& ray, Row& row) {
    const Traced c = trace(sub, tb, ray, row);
    if (!c.ref.hit) return;
    ++row.shouldEnter;
    const int ours = oursCrossings(sub.shape, ray), textbook = textbookCrossings(tb, ray);
    const bool oursLeaks = ours == 0 || ours % 2, textbookLeaks = textbook == 0 || textbook % 2;
    if (!oursLeaks && !textbookLeaks) return;
    // Within the band either answer is right (the reference itself flips there).
    bool partDiffers;
    if (test::inBand(sub.ref, test::toRef(ray), c.ref, Real(c.unit * test::Tolerance{}.bandUlps), partDiffers)) return;
    row.ours.leaks += oursLeaks;
    row.textbook.leaks += textbookLeaks;
}

// HARD_CASES #10, #11: `perHit` secondary rays from each primary hit, half leaving the solid and
// half entering it (a disk: all leaving, to either side). Both intersectors spawn from their own
// hit point and normal with the same random numbers (a copy of the generator); a direction is
// used only if it also leaves (enters) by the true normal, so every hit counted is a wrong one.
template <class Sub, class Tb>
void traceSecondary(const Sub& sub, const Tb& tb, const Ray& primary, Rng& rng, int perHit, Row& row) {
    const Traced c = trace(sub, tb, primary, row);
    if (!c.ref.hit || !(dot(c.ref.n, c.ref.n) > 0)) return;
    const Vec3d nRef(test::toLD(c.ref.n));
    for (int j = 0; j < perHit; ++j) {
        const bool leave = !sub.closed() || j % 2 == 0;
        const double side = sub.closed() ? (leave ? 1.0 : -1.0) : (j % 2 ? 1.0 : -1.0);
        Rng copy = rng;
        const Vec3 wOurs = test::hemisphereDirection(rng, c.s.n * float(side));
        const Vec3 wTextbook = test::hemisphereDirection(copy, c.textbook.n * float(side));
        auto usable = [&](const Vec3& w) { return isFinite(w) && dot(Vec3d(w), nRef) * side > 0; };
        if (c.ours && usable(wOurs)) {
            Ray r;
            r.o = offsetRayOrigin(c.s.p, c.s.pError, c.s.n, wOurs);
            r.d = wOurs;
            ShapeHit h;
            const bool hit = sub.shape.intersect(r, h);
            if (leave) {
                ++row.ours.outgoing;
                row.ours.selfHits += hit;
            } else {
                ++row.ours.entering;
                bool once = hit && sub.shape.surface(r, h).inside;
                if (once) {
                    r.tMin = h.t;
                    once = !sub.shape.occluded(r);
                }
                row.ours.refractFails += !once;
            }
        }
        if (c.textbook.hit && usable(wTextbook)) {
            Ray r;
            r.o = c.textbook.p;
            r.d = wTextbook;
            r.tMin = 1e-4f;  // the common epsilon
            const TextbookHit h = textbookIntersect(tb, r);
            if (leave) {
                ++row.textbook.outgoing;
                row.textbook.selfHits += h.hit;
            } else {
                ++row.textbook.entering;
                r.tMin = h.t;
                row.textbook.refractFails += !h.hit || textbookIntersect(tb, r).hit;  // h.t: inf on a miss
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Ray generators, in the shape's canonical coordinates (support/subjects.h) unless they say so.

Vec3d aroundZ(const Vec3d& v, double phi) {
    const double c = std::cos(phi), s = std::sin(phi);
    return {c * v.x - s * v.y, s * v.x + c * v.y, v.z};
}
// A unit vector perpendicular to the unit vector d, at random.
Vec3d perpendicular(Rng& rng, const Vec3d& d) { return normalize(cross(d, rng.direction())); }
// k ulps of the placement: half from the unit tests' sweep, half uniform in [-64, 64].
double sweepUlps(Rng& rng, long i) {
    static const std::vector<double> sweep = test::sweepOffsets();
    return i % 2 ? sweep[size_t(i / 2) % sweep.size()] : std::round(rng.uniform(-64, 64));
}
// The largest radius of a frustum.
template <class Sub> double maxRadius(const Sub& s) { return std::fmax(s.spec.r0, s.spec.r1); }

// #1, #12, #22: random rays from outside (and a quarter from inside) at interior and rim points,
// with direction lengths 1, 1e-3 and 1e3.
template <class Sub>
Ray randomHit(const Sub& sub, Rng& rng, long i) {
    Ray r = test::primaryRay(sub, rng, sub.closed() && i % 4 == 3);
    r.d = r.d * (i % 3 == 0 ? 1.0f : (i % 3 == 1 ? 1e-3f : 1e3f));
    return r;
}

// #2–#5: parallel to the axis (on it, inside the radius, on the widest rim's line and ±1e-6 and
// ±k ulps off it), from below, above and inside; for a cone half of them along a generator line.
template <class Sub>
Ray axisParallel(const Sub& sub, Rng& rng, long i) {
    const double phi = rng.uniform(0, 2 * M_PI), H = sub.spec.height, r0 = sub.spec.r0, r1 = sub.spec.r1;
    const Vec3d radial(std::cos(phi), std::sin(phi), 0);
    const double special[] = {0, 1e-6, -1e-6, sweepUlps(rng, i) * sub.P.unit, -rng.uniform(0, maxRadius(sub))};
    const double off = special[i % 5];
    if (r0 != r1 && i % 2) {  // along a generator, from two heights below the base
        const Vec3d g = radial * (r1 - r0) + Vec3d(0, 0, H);
        return sub.P.ray(radial * (r0 + off) - g * 2.0, g);
    }
    const Vec3d xy = radial * std::fmax(0.0, (i % 7 == 0 ? 0.0 : maxRadius(sub)) + off);
    const int from = int(rng.uniform(0, 3));  // below, above, inside
    const double z = from == 0 ? -5 : (from == 1 ? H + 5 : H * rng.uniform(0.1, 0.9));
    const double dz = from == 0 ? 1 : (from == 1 ? -1 : (rng.uniform() < 0.5 ? 1 : -1));
    return sub.P.ray(xy + Vec3d(0, 0, z), {0, 0, dz});
}

// #6: o = (-5, y, z) turned about the axis, d = (1, 0, 0) turned alike, y = r(z) ± k ulps;
// the sphere: a random direction with the same offset from the centre.
template <class Sub>
Ray tangentSweep(const Sub& sub, Rng& rng, long i) {
    const double k = sweepUlps(rng, i) * sub.P.unit;
    if constexpr (IsFrustum<Sub>::value) {
        const double phi = rng.uniform(0, 2 * M_PI), z = sub.spec.height * rng.uniform(0.1, 0.9);
        return sub.P.ray(aroundZ({-5, sub.radiusAt(z) + k, z}, phi), aroundZ({1, 0, 0}, phi));
    } else {
        const Vec3d d = rng.direction();
        return sub.P.ray(perpendicular(rng, d) * (sub.radius + k) - d * 5.0, d);
    }
}

// #7: from 1e4 away, passing the side at y = r(1 ± 10^u), u in [-6, 0] (the textbook b² − 4ac
// wrongly hits up to y ≈ 2).
template <class Sub>
Ray farGrazing(const Sub& sub, Rng& rng, long i) {
    const double rel = 1 + (i % 2 ? 1 : -1) * std::pow(10.0, rng.uniform(-6, 0));
    if constexpr (IsFrustum<Sub>::value) {
        const double phi = rng.uniform(0, 2 * M_PI), z = sub.spec.height * rng.uniform(0.1, 0.9);
        return sub.P.ray(aroundZ({-1e4, sub.radiusAt(z) * rel, z}, phi), aroundZ({1, 0, 0}, phi));
    } else {
        const Vec3d d = rng.direction();
        return sub.P.ray(perpendicular(rng, d) * (sub.radius * rel) - d * 1e4, d);
    }
}

// #8, #9: a camera far away aimed at interior points (or points of the axis): half of the rays
// from 1e5 away (far-oblique: the world origin itself, #8), half from 1e6 away; `dScale`
// multiplies the unit direction (1e±18: coefficients beyond float's range).
template <class Sub>
Ray distantCamera(const Sub& sub, Rng& rng, long i, float dScale) {
    Vec3d target = sub.interiorPoint(rng);
    if constexpr (IsFrustum<Sub>::value)
        if (i % 4 == 1) target = {0, 0, sub.spec.height * rng.uniform(0.01, 0.99)};
    const Vec3d world = Vec3d(sub.P.point(target));
    Vec3d camera = world + rng.direction() * (i % 2 ? 1e6 : 1e5);
    if (i % 2 == 0 && sub.P.name != "origin") camera = {0, 0, 0};
    Ray r;
    r.o = Vec3(camera);
    r.d = Vec3(normalize(world - Vec3d(r.o))) * dScale;
    return r;
}

// #13: tMax just below / above the first hit, tMin just past it, tMin past the far side; 16 ulps
// of the scale (twice the band) from the true roots.
template <class Sub>
Ray tRange(const Sub& sub, Rng& rng, long i) {
    Ray r = test::primaryRay(sub, rng, false);
    test::RefRay rr = test::toRef(r);
    const RefHit first = refIntersect(sub.ref, rr);
    if (!first.hit) return r;
    const double scale = std::fmax(double(maxComponent(abs(r.o))), double(refScale(sub.ref)));
    const float margin = float(16 * test::ulpAt(std::fmax(scale, double(maxComponent(abs(test::toLD(first.p)))))));
    const float t1 = float(first.t);
    switch (i % 4) {
        case 0:
            r.tMax = t1 - margin;
            break;
        case 1:
            r.tMax = t1 + margin;
            break;
        case 2:
            r.tMin = t1 + margin;
            break;
        default: {
            rr.tMin = first.t + Real(margin);
            const RefHit second = refIntersect(sub.ref, rr);
            r.tMin = (second.hit ? float(second.t) : t1) + margin;
        }
    }
    return r;
}

// #14–#16, a cone with its apex at the base: rays at points just above the apex (heights
// 1e-7..1e-1), rays through the apex point exactly, and rays across the other nappe below it.
template <class Sub>
Ray apex(const Sub& sub, Rng& rng, long i) {
    const double kappa = (sub.spec.r1 - sub.spec.r0) / sub.spec.height;
    const double phi = rng.uniform(0, 2 * M_PI);
    if (i % 3 == 0) {
        const double z = sub.spec.height * std::pow(10.0, rng.uniform(-7, -1));
        const Vec3d target = aroundZ({kappa * z * 0.98 * std::sqrt(rng.uniform()), 0, z}, phi);
        const Vec3d d = rng.direction();
        return sub.P.ray(target - d * rng.uniform(2, 20), d);
    }
    if (i % 3 == 1) {
        const Vec3d d = rng.direction();
        return sub.P.ray(d * -5.0, d);
    }
    const double z = -rng.uniform(0.01, 3);
    return sub.P.ray(aroundZ({-5, rng.uniform(-1, 1) * kappa * -z, z}, phi),
                     aroundZ({1, 0, rng.uniform(-0.1, 0.1)}, phi));
}

// #18: the needle at shallow angles (1e-3..0.1 rad) to its axis and across it; the coin at
// shallow angles to its faces and edge-on at its thin side.
template <class Sub>
Ray shallow(const Sub& sub, Rng& rng, long i) {
    const double r = sub.spec.r0, H = sub.spec.height, a = rng.logUniform(1e-3, 0.1);
    if (H > r) {  // needle
        if (i % 2) return sub.P.ray({-1, rng.uniform(-1.2, 1.2) * r, rng.uniform(0.05, 0.95) * H}, {1, 0, 0});
        return sub.P.ray({-0.5 * H * std::sin(a), rng.uniform(-1.5, 1.5) * r, 0.5 * H * (1 - std::cos(a))},
                         {std::sin(a), 0, std::cos(a)});
    }
    if (i % 2) {
        const double x = rng.uniform(-0.9, 0.9) * r;
        return sub.P.ray({x - 2 * r * std::cos(a), 0.1 * r, H / 2 + 2 * r * std::sin(a)},
                         {std::cos(a), 0, -std::sin(a)});
    }
    const Vec3d radial = aroundZ({1, 0, 0}, rng.uniform(0, 2 * M_PI));
    return sub.P.ray(radial * (3 * r) + Vec3d(0, 0, H * rng.uniform(0.01, 0.99)), -radial);
}

// #19: from 3 sizes away at a rim point, toward an interior point, moved 0 (half of them) or up to
// ±16 ulps across the rim or along it. The disk: from either side, at shallow angles too.
template <class Sub>
Ray rimRay(const Sub& sub, Rng& rng, long i) {
    const Vec3d rim = sub.rimPoint(rng);
    Vec3d d;
    if constexpr (IsFrustum<Sub>::value) {
        d = normalize(sub.interiorPoint(rng) - rim);
    } else {
        d = rng.direction();
        if (std::fabs(d.z) < 0.05) d.z = std::copysign(0.05, d.z);
        d = normalize(d);
    }
    const Vec3d across = normalize(cross(d, cross(Vec3d(rim.x, rim.y, 0), Vec3d(0, 0, 1)) + Vec3d(1e-9, 0, 0)));
    const Vec3d along = cross(d, across);
    const double k = i % 4 < 2 ? 0.0 : std::round(rng.uniform(-16, 16));
    return sub.P.ray(rim - d * (3 * sub.size()) + (i % 2 ? across : along) * (k * sub.P.unit), d);
}

// #20, #21: a good ray broken: NaN or ±Inf in one component of o or d, NaN tMin or tMax, a zero
// or denormal direction. Nothing may be hit.
template <class Sub>
Ray invalidRay(const Sub& sub, Rng& rng, long i) {
    Ray r = test::primaryRay(sub, rng, false);
    const float values[] = {NAN, INFINITY, -INFINITY};
    const int axis = int(i / 10) % 3;
    switch (i % 10) {
        case 0:
        case 1:
        case 2:
            r.o[axis] = values[i % 10];
            break;
        case 3:
        case 4:
        case 5:
            r.d[axis] = values[i % 10 - 3];
            break;
        case 6:
            r.tMin = NAN;
            break;
        case 7:
            r.tMax = NAN;
            break;
        case 8:
            r.d = (i / 10) % 2 ? Vec3(0, 0, 0) : Vec3(-0.0f, 0, -0.0f);
            break;
        default:  // every component denormal, FLT_MIN/2 .. FLT_MIN/256
            r.d = normalize(r.d) * (FLT_MIN / float(2 << int(i / 10 % 8)));
    }
    return r;
}

// ---------------------------------------------------------------------------------------------
// The table: groups × shapes × placements.

std::vector<Row> gRows;
std::vector<std::pair<std::string, std::string>> gGroups;  // label, what its rays are

uint64_t seedOf(const std::string& s) {
    uint64_t h = 1469598103934665603ull;  // FNV-1a: the same seed on every machine and compiler
    for (const unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    return h;
}

// Speed: the row's primary rays again, in a tight loop, for each intersector; the best of 5 passes
// (the least disturbed by whatever else the machine runs). Ours is intersect() plus surface() on a
// hit, which is what a closest hit costs, and intersect() alone (what Embree calls per candidate);
// the textbook's intersect already makes p and n.
template <class Sub, class Tb>
void timeRow(const Sub& sub, const Tb& tb, Row& row) {
    using Clock = std::chrono::steady_clock;
    auto best = [&](auto&& pass) {
        double ns = INFINITY;
        for (int k = 0; k < 5; ++k) {
            const auto t0 = Clock::now();
            pass();
            ns = std::fmin(ns, std::chrono::duration<double, std::nano>(Clock::now() - t0).count());
        }
        return ns / double(row.primaries.size());
    };
    volatile float sink = 0;  // keeps the inlined textbook code from being optimised away
    row.oursNs = best([&] {
        for (const Ray& r : row.primaries) {
            ShapeHit h;
            if (sub.shape.intersect(r, h)) sink = sink + sub.shape.surface(r, h).p.x;
        }
    });
    row.oursIntersectNs = best([&] {
        for (const Ray& r : row.primaries) {
            ShapeHit h;
            sink = sink + float(sub.shape.intersect(r, h));
        }
    });
    row.textbookNs = best([&] {
        for (const Ray& r : row.primaries) {
            const TextbookHit h = textbookIntersect(tb, r);
            if (h.hit) sink = sink + h.p.x + h.n.x;
        }
    });
    row.primaries = {};
}

template <class Sub>
double thinnest(const Sub& s) {
    if constexpr (IsFrustum<Sub>::value)
        return std::fmin(s.spec.height, maxRadius(s));
    else
        return s.radius;
}

// Runs body(sub, textbook, rng, row) for each placement and keeps the rows. A shape thinner than
// the tangency band (the needle 1e5 away: radius 1e-4, band 0.06) is skipped: every ray near it
// is within the band, where the band probes (8 ulps apart) cannot even tell where it is.
template <class Make, class Body>
void rows(const std::string& group, const std::string& shape, Make make, Body body) {
    for (const Placement& P : test::placements()) {
        const auto sub = make(P);
        Row row;
        row.group = group;
        row.shape = shape;
        row.placement = P.name;
        const double band = test::Tolerance{}.bandUlps * P.unit;
        if (!sub.invalid.empty()) {
            row.skipped = "not a valid shape there: \"" + sub.invalid + "\"";
        } else if (thinnest(sub) < band) {
            char why[96];
            std::snprintf(why, sizeof why, "thinner (%g) than the tangency band there (%g)", thinnest(sub), band);
            row.skipped = why;
        } else {
            Rng rng(seedOf(group + "/" + shape + "/" + P.name));
            body(sub, textbookOf(sub), rng, row);
            timeRow(sub, textbookOf(sub), row);
        }
        gRows.push_back(row);
    }
}

enum Shapes : unsigned {
    kCylinder = 1,
    kCone = 2,
    kPointed = 4,
    kNearCylinder = 8,  // δ = 1e-7
    kNearCylinders = 16,  // δ = 1e-4, 1e-2
    kSphere = 32,
    kDisk = 64,
    kNeedle = 128,
    kCoin = 256,
    kFrustums = kCylinder | kCone | kPointed | kNearCylinder,
    kAll = kFrustums | kNearCylinders | kSphere | kDisk | kNeedle | kCoin,
};

// The shapes of HARD_CASES.md: C, K, the pointed cone (apex at the base), near-cylinder cones
// r1 = r0(1 + δ), the unit sphere and disk, the needle and the coin. `Which` is a template
// argument so that a group's generators are instantiated only for the shapes they apply to.
template <unsigned Which, class Body>
void forShapes(const std::string& group, const std::string& what, Body body) {
    using test::FrustumSpec;
    gGroups.emplace_back(group, what);
    auto cylinder = [](FrustumSpec s) { return [s](const Placement& P) { return test::makeCylinder(P, s); }; };
    auto cone = [](FrustumSpec s) { return [s](const Placement& P) { return test::makeCone(P, s); }; };
    const auto start = std::chrono::steady_clock::now();
    if constexpr (Which & kCylinder) rows(group, "cylinder r 1, h 2", cylinder({1, 1, 2, true}), body);
    if constexpr (Which & kCone) rows(group, "cone 1 → 0.5", cone({1, 0.5, 2, true}), body);
    if constexpr (Which & kPointed) rows(group, "pointed cone 0 → 1", cone({0, 1, 2, true}), body);
    if constexpr (Which & kNearCylinder) rows(group, "cone 1 → 1 + 1e-7", cone({1, 1 + 1e-7, 2, true}), body);
    if constexpr (Which & kNearCylinders) {
        rows(group, "cone 1 → 1 + 1e-4", cone({1, 1 + 1e-4, 2, true}), body);
        rows(group, "cone 1 → 1 + 1e-2", cone({1, 1 + 1e-2, 2, true}), body);
    }
    if constexpr (Which & kNeedle) rows(group, "needle r 1e-4, h 1", cylinder({1e-4, 1e-4, 1, true}), body);
    if constexpr (Which & kCoin) rows(group, "coin r 1, h 1e-4", cylinder({1, 1, 1e-4, true}), body);
    auto sphere = [](const Placement& P) { return test::makeSphere(P); };
    auto disk = [](const Placement& P) { return test::makeDisk(P); };
    if constexpr (Which & kSphere) rows(group, "sphere r 1", sphere, body);
    if constexpr (Which & kDisk) rows(group, "disk r 1", disk, body);
    std::fprintf(stderr, "%-34s %6.2f s\n", group.c_str(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

// A group of `n` primary rays from `make(sub, rng, i)`.
template <class Make>
auto primaries(long n, Make make) {
    return [n, make](const auto& sub, const auto& tb, Rng& rng, Row& row) {
        for (long i = 0; i < n; ++i) trace(sub, tb, make(sub, rng, i), row);
    };
}

std::string number(double x) {
    char buf[32];
    if (x == 0) return "0";
    std::snprintf(buf, sizeof buf, x < 10 ? "%.2g" : (x < 1e5 ? "%.0f" : "%.1e"), x);
    return buf;
}
std::string perMillion(long count, long of) {
    if (of == 0) return "—";
    return number(1e6 * double(count) / double(of));
}
std::string countAndRate(long count, long of) {
    if (count == 0) return "0";
    return std::to_string(count) + " (" + perMillion(count, of) + ")";
}
std::string pair(const std::string& ours, const std::string& textbook) { return ours + " / " + textbook; }
std::string rays(long n) {
    char buf[32];
    std::snprintf(buf, sizeof buf, n >= 1000 ? "%.3gk" : "%.0f", n >= 1000 ? double(n) / 1e3 : double(n));
    return buf;
}

void printTable() {
    std::printf(
        "| group (HARD_CASES #) | shape | placement | rays | ns/ray | t err (ulp·cos θ) | residual (ulp) | wrong "
        "hit/miss (ppm) | bad | self-hits ppm | refraction fails ppm | rim leaks ppm |\n"
        "|---|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n");
    for (const Row& r : gRows) {
        if (!r.skipped.empty()) {
            std::printf("| %s | %s | %s | — | skipped: %s ||||||||\n", r.group.c_str(), r.shape.c_str(),
                        r.placement.c_str(), r.skipped.c_str());
            continue;
        }
        const Stats &o = r.ours, &t = r.textbook;
        std::string count = rays(r.rays);
        if (r.secondary) count += " + " + rays(o.outgoing) + " out + " + rays(o.entering) + " in";
        if (r.rim) count += " (" + rays(r.shouldEnter) + " enter)";
        const bool solid = r.shape.find("disk") == std::string::npos;
        auto rates = [](long ours, long oursOf, long textbook, long textbookOf) {
            return pair(perMillion(ours, oursOf), perMillion(textbook, textbookOf));
        };
        const std::string none = "—";
        const std::string self = r.secondary ? rates(o.selfHits, o.outgoing, t.selfHits, t.outgoing) : none;
        const std::string refr =
            r.secondary && solid ? rates(o.refractFails, o.entering, t.refractFails, t.entering) : none;
        const std::string leaks = r.rim && solid ? rates(o.leaks, r.shouldEnter, t.leaks, r.shouldEnter) : none;
        char ns[32];
        std::snprintf(ns, sizeof ns, "%.0f (%.0f) / %.0f", r.oursNs, r.oursIntersectNs, r.textbookNs);
        std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", r.group.c_str(), r.shape.c_str(),
                    r.placement.c_str(), count.c_str(), ns, pair(number(o.maxT), number(t.maxT)).c_str(),
                    pair(number(o.maxResidual), number(t.maxResidual)).c_str(),
                    pair(countAndRate(o.wrong, r.rays), countAndRate(t.wrong, r.rays)).c_str(),
                    pair(std::to_string(o.bad), std::to_string(t.bad)).c_str(), self.c_str(), refr.c_str(),
                    leaks.c_str());
    }
}

void printLegend() {
    std::printf(
        "Every cell is **ours / textbook**. *Ours*: renderer/geometry (cylinder.h, cone.h, sphere.h, disk.h: double-"
        "precision local frame, stable roots, reprojected hit point with pError). *Textbook*: the float formulas in "
        "tools/hardcases/hardcase_report.cpp: the side (x − m)⊥² = r(s)² expanded into a·t² + b·t + c in world space, "
        "D = b² − 4ac and t = (−b ± √D)/2a in float, each root kept if 0 ≤ s ≤ H, caps by plane intersection and a "
        "radius test, the hit point o + t·d, normals from that point. Ground truth: tests/base/support/reference.h "
        "(binary128, from the same float inputs).\n\n"
        "- **ns/ray**: single-threaded time per primary ray of the row (secondary rays not included), best of 5 "
        "passes; ours is `intersect` plus `surface` on a hit (the cost of a closest hit) and, in brackets, "
        "`intersect` alone (the cost of a candidate in Embree's traversal); the textbook's intersection makes t, p "
        "and n. Without Embree: the shapes are called directly.\n"
        "- **placement**: *origin* — the shape at the origin on the z axis; *far-oblique* — the same moved 1e5 away "
        "(70001.3, −58003.7, 41002.9) onto an oblique axis (support/shape_check.cpp).\n"
        "- **t err**: max |t − t_ref|·|d|·max(|cos θ|, 1e-3) in ulps of the problem scale (the largest coordinate of "
        "ray origin, shape and true hit point; 1e5 or more far-oblique, so t ≈ 10 is exact to a tiny fraction of such "
        "an ulp), over rays both hit outside the band. cos θ (θ from the surface normal) is the ray's conditioning, "
        "the allowance the unit tests make; a textbook figure of 10⁴–10⁷ means it returned a different surface, "
        "typically the far side after missing the near one at a rim.\n"
        "- **residual**: max distance of the returned hit point from the true surface, in ulps of max(|p|, shape "
        "size), over hits that are not false hits.\n"
        "- **wrong hit/miss**: disagreements with the ground truth outside the tangency band (8 ulps of the scale: "
        "the reference re-run with the ray moved that far across itself, and with tMin/tMax moved that far; "
        "support/shape_check.h `inBand`); count (per million rays).\n"
        "- **bad**: hits with a non-finite t, point or normal, or a normal off unit length by more than 1e-5.\n"
        "- **self-hits**: outgoing secondary rays (16 per primary hit, the disk 32 to either side; directions as in "
        "support/properties.h, half within 1e-7…1e-1 rad of the tangent plane) that hit the shape again; the solids "
        "are convex, so every such hit is wrong. Ours start at `offsetRayOrigin(p, pError, n, w)`; **the textbook's "
        "start at its plain o + t·d hit point with the common `t > 1e-4` epsilon**. Both use their own normal and "
        "the same random numbers; a direction counts only if it also leaves by the true normal.\n"
        "- **refraction fails**: entering secondary rays (16 per primary hit) that do not find exactly one exit "
        "(ours: from `offsetRayOrigin` inward, the exit must say `inside`, nothing beyond it; textbook: from "
        "o + t·d with t > 1e-4, one hit and nothing beyond it).\n"
        "- **rim leaks**: rays aimed at rim points that the ground truth says enter the solid, but that get no hit "
        "or an odd number of crossings when traced on with tMin = the last hit; per million of the entering rays "
        "(the count in the rays column), rays within the band excluded.\n"
        "- Seeds are fixed (FNV-1a of the row's name): a build prints the same figures every run, timings aside.\n\n");
}

void printGroups() {
    std::printf("\n### The groups\n\n");
    for (const auto& [label, what] : gGroups) std::printf("- **%s**: %s\n", label.c_str(), what.c_str());
}

void printNotMeasured() {
    std::printf(
        "\n### Not measured here\n\n"
        "- **#17 against the cylinder**: the near-cylinder cones are measured against their own ground truth; that "
        "they match the cylinder up to δ is ctest's `Cone.Case17NearCylinder`.\n"
        "- **#23** (invalid shapes are rejected at load) and **#27** (bounds) have no textbook counterpart; ctest "
        "checks them (`*.Case23Validation`, `*.Case27Bounds`).\n"
        "- **#24** for the textbook: it has no separate occluded test (ours: the last line of this page).\n"
        "- **#25** (`rtcIntersect1` and the packet/stream entry points) and **#26** (the light quad): they need "
        "Embree, which this tool does not link; the shapes are called directly, not through their user-geometry "
        "adapter.\n"
        "- The coin 1e5 away is not a shape (its base and top round to one float point) and the needle 1e5 away is "
        "thinner than the band, so both far-oblique rows are skipped; the unit tests' extra near-oblique placement "
        "(10 from the origin) is not in this report. For the same reason group 08, 09 leaves out the needle (from "
        "1e5–1e6 away the band is 600–5000 times its radius).\n"
        "- Flush-to-zero / denormals-are-zero: the report runs in the default floating-point mode; the unit tests "
        "repeat #10, #11, #20, #21 and #24 with FTZ/DAZ on, as in Embree's threads.\n");
}

}  // namespace
}  // namespace penumbra

int main() {
    using namespace penumbra;
    const auto start = std::chrono::steady_clock::now();
    // Rays per row: the two float intersectors take about 1 µs a ray, the binary128 reference
    // (hit, residuals, and the band where a figure depends on it) 5–20 µs; that sets these counts.
    const long n = 25000;
#define RAYS(count, generator) primaries(count, [](const auto& s, Rng& g, long i) { return generator; })
    forShapes<kAll>("01, 12, 22 random hits",
                    "from 2–20 sizes away (a quarter from inside) at interior points and (a quarter) rim points, "
                    "direction lengths 1, 1e-3, 1e3",
                    RAYS(2 * n, randomHit(s, g, i)));
    forShapes<kFrustums>("02–05 parallel to the axis",
                         "on the axis, inside the radius, on the line of the widest rim and 1e-6 or ±k ulps off it, "
                         "from below, above and inside; for cones half along a generator line instead",
                         RAYS(n, axisParallel(s, g, i)));
    forShapes<kFrustums | kSphere>("06 tangent sweep",
                                   "o = (−5, r(z) + k ulp, z), d = (1, 0, 0), turned about the axis; k from the unit "
                                   "tests' sweep (±1…16, 24…4096) or uniform in ±64",
                                   RAYS(n, tangentSweep(s, g, i)));
    forShapes<kFrustums | kSphere>("07 far grazing",
                                   "o = (−1e4, y, z), d = (1, 0, 0), turned about the axis, y = r(z)·(1 ± 10^u), "
                                   "u uniform in [−6, 0]",
                                   RAYS(n, farGrazing(s, g, i)));
    // Not the needle: from 1e5–1e6 away the band (0.06–0.5) is 600–5000 times its radius.
    forShapes<kAll & ~kNearCylinders & ~kNeedle>("08, 09 camera 1e5 / 1e6 away",
                                                 "a camera 1e5 away (far-oblique: the world origin) or 1e6 away "
                                                 "aimed at interior points and points of the axis",
                                                 RAYS(n, distantCamera(s, g, i, 1.0f)));
    forShapes<kCylinder | kCone | kSphere | kDisk>("09 camera 1e6 away, \\|d\\| = 1e±18",
                                                   "the camera 1e6 away, direction lengths 1e18 and 1e-18 (the "
                                                   "textbook's b² and 4ac overflow at 1e18)",
                                                   RAYS(n, distantCamera(s, g, 2 * i + 1, i % 2 ? 1e18f : 1e-18f)));
    forShapes<kAll & ~kNearCylinders>(
        "10, 11 secondary rays", "12.5k primary rays as in group 01 (none rescaled), 32 secondary rays per hit",
        [n](const auto& sub, const auto& tb, Rng& rng, Row& row) {
            row.secondary = true;
            for (long i = 0; i < n / 2; ++i)
                traceSecondary(sub, tb, test::primaryRay(sub, rng, sub.closed() && i % 4 == 3), rng, 32, row);
        });
    forShapes<kCylinder | kCone | kSphere | kDisk>("13 tMin / tMax",
                                                   "tMax 16 ulps below / above the first true hit, tMin 16 ulps past "
                                                   "it, tMin 16 ulps past the far side",
                                                   RAYS(n, tRange(s, g, i)));
    forShapes<kPointed>("14–16 apex, other nappe",
                        "at points 1e-7…1e-1 above the apex, through the apex point exactly, across the other nappe",
                        RAYS(2 * n, apex(s, g, i)));
    forShapes<kNeedle | kCoin>("18 shallow and edge-on",
                               "the needle at 1e-3…0.1 rad to its axis and across it; the coin at 1e-3…0.1 rad to its "
                               "faces and edge-on at its side",
                               RAYS(n, shallow(s, g, i)));
    forShapes<kFrustums | kCoin | kDisk>(
        "19 rim",
        "from 3 sizes away through a rim point toward an interior point, half exactly, half moved up to ±16 ulps "
        "across the rim or along it; the disk from either side, at least 0.05 rad off its plane",
        [n](const auto& sub, const auto& tb, Rng& rng, Row& row) {
            row.rim = true;
            for (long i = 0; i < 2 * n; ++i) traceRim(sub, tb, rimRay(sub, rng, i), row);
        });
    forShapes<kCylinder | kCone | kPointed | kSphere | kDisk>(
        "20, 21 NaN, Inf, zero, denormal",
        "a good ray with NaN or ±Inf in one component of o or d, NaN tMin or tMax, a zero or an all-denormal "
        "direction: nothing may be hit",
        RAYS(n, invalidRay(s, g, i)));
#undef RAYS

    printLegend();
    printTable();
    printGroups();
    printNotMeasured();
    std::printf(
        "\nHARD_CASES #24 (ours; the textbook has no separate occluded test): occluded ≠ intersect for %ld of the "
        "%ld primary rays above.\n\nRun time %.1f s, single-threaded.\n",
        gOccludedDisagrees, gRaysTraced,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return 0;
}
