#include "support/reference.h"

#include <cmath>

namespace penumbra::test {

namespace {

Real maxR(Real a, Real b) { return a > b ? a : b; }
Real minR(Real a, Real b) { return a < b ? a : b; }
Real maxAbs(const V3& v) { return maxR(absR(v.x), maxR(absR(v.y), absR(v.z))); }

// Distance from (x, y) to the segment (ax, ay)–(bx, by) in the plane.
Real segmentDistance(Real x, Real y, Real ax, Real ay, Real bx, Real by) {
    const Real ex = bx - ax, ey = by - ay;
    const Real len2 = ex * ex + ey * ey;
    Real s = len2 > 0 ? ((x - ax) * ex + (y - ay) * ey) / len2 : Real(0);
    s = minR(maxR(s, Real(0)), Real(1));
    const Real dx = x - (ax + s * ex), dy = y - (ay + s * ey);
    return sqrtR(dx * dx + dy * dy);
}

struct Candidates {
    Real t[4];
    RefPart part[4];
    int count = 0;
    void add(Real ti, RefPart p) {
        t[count] = ti;
        part[count++] = p;
    }
};

RefHit closest(const Candidates& c, const RefRay& ray) {
    RefHit h;
    for (int i = 0; i < c.count; ++i)
        if (c.t[i] > ray.tMin && c.t[i] < ray.tMax && (!h.hit || c.t[i] < h.t)) {
            h.hit = true;
            h.t = c.t[i];
            h.part = c.part[i];
        }
    if (h.hit) h.p = ray.o + ray.d * h.t;
    return h;
}

}  // namespace

Real sqrtR(Real x) {
    if (!(x > 0)) return 0;
    Real y = std::sqrt((long double)x);  // 64 bits, two Newton steps give all 113
    y = (y + x / y) / 2;
    y = (y + x / y) / 2;
    return y;
}

RefRay toRef(const Ray& r) { return {toV3(r.o), toV3(r.d), Real(r.tMin), Real(r.tMax)}; }

// ---------------------------------------------------------------------------------------------
// Frustum: axis a from base, s = (p - base)·a ∈ [0, H], radius r0 + κ·s.

RefFrustum refFrustum(const Vec3& base, const Vec3& top, float r0, float r1, bool caps) {
    return {toV3(base), toV3(top), Real(r0), Real(r1), caps};
}

RefHit refIntersect(const RefFrustum& k, const RefRay& ray) {
    const V3 axis = k.top - k.base;
    const Real H = lengthR(axis);
    const V3 a = axis / H;
    const Real kappa = (k.r1 - k.r0) / H;
    const V3 w = ray.o - k.base;
    const Real s0 = dot(w, a), ds = dot(ray.d, a);
    const V3 wp = w - a * s0, dp = ray.d - a * ds;
    const Real h0 = k.r0 + kappa * s0;  // radius of the cone at the origin's height
    const Real qa = dot(dp, dp) - kappa * kappa * ds * ds;
    const Real qb = dot(wp, dp) - kappa * h0 * ds;
    const Real qc = dot(wp, wp) - h0 * h0;

    Candidates c;
    auto addSide = [&](Real t) {
        const Real s = s0 + t * ds;
        if (s >= 0 && s <= H) c.add(t, RefPart::Side);
    };
    if (qa != 0) {
        const Real disc = qb * qb - qa * qc;
        if (disc >= 0) {
            const Real sq = sqrtR(disc);
            addSide((-qb - sq) / qa);
            addSide((-qb + sq) / qa);
        }
    } else if (qb != 0) {
        addSide(-qc / (2 * qb));
    }
    if (k.caps && ds != 0) {
        const Real tb = -s0 / ds, tt = (H - s0) / ds;
        const V3 pb = wp + dp * tb, pt = wp + dp * tt;
        if (dot(pb, pb) <= k.r0 * k.r0) c.add(tb, RefPart::BaseCap);
        if (dot(pt, pt) <= k.r1 * k.r1) c.add(tt, RefPart::TopCap);
    }
    RefHit h = closest(c, ray);
    if (h.hit) h.n = refNormal(k, h.part, h.p);
    return h;
}

V3 refNormal(const RefFrustum& k, RefPart part, const V3& p) {
    const V3 axis = k.top - k.base;
    const Real H = lengthR(axis);
    const V3 a = axis / H;
    if (part == RefPart::BaseCap) return -a;
    if (part == RefPart::TopCap) return a;
    if (part != RefPart::Side) return {};
    const V3 w = p - k.base;
    const V3 radial = w - a * dot(w, a);
    const Real rho = lengthR(radial);
    if (!(rho > 0)) return {};
    const Real kappa = (k.r1 - k.r0) / H;
    return normalizeR(radial / rho - a * kappa);
}

Real refDistance(const RefFrustum& k, const V3& p) {
    const V3 axis = k.top - k.base;
    const Real H = lengthR(axis);
    const V3 a = axis / H;
    const V3 w = p - k.base;
    const Real s = dot(w, a);
    const Real rho = lengthR(w - a * s);
    Real d = segmentDistance(rho, s, k.r0, 0, k.r1, H);
    if (k.caps) {
        d = minR(d, segmentDistance(rho, s, 0, 0, k.r0, 0));
        d = minR(d, segmentDistance(rho, s, 0, H, k.r1, H));
    }
    return d;
}

Real refScale(const RefFrustum& k) { return maxR(maxR(maxAbs(k.base), maxAbs(k.top)), maxR(k.r0, k.r1)); }

// ---------------------------------------------------------------------------------------------

RefSphere refSphere(const Vec3& c, float r) { return {toV3(c), Real(r)}; }

RefHit refIntersect(const RefSphere& s, const RefRay& ray) {
    const V3 w = ray.o - s.c;
    const Real a = dot(ray.d, ray.d), b = dot(w, ray.d), c = dot(w, w) - s.r * s.r;
    Candidates cand;
    const Real disc = b * b - a * c;
    if (disc >= 0) {
        const Real sq = sqrtR(disc);
        cand.add((-b - sq) / a, RefPart::Side);
        cand.add((-b + sq) / a, RefPart::Side);
    }
    RefHit h = closest(cand, ray);
    if (h.hit) h.n = refNormal(s, h.part, h.p);
    return h;
}

V3 refNormal(const RefSphere& s, RefPart, const V3& p) { return normalizeR(p - s.c); }
Real refDistance(const RefSphere& s, const V3& p) { return absR(lengthR(p - s.c) - s.r); }
Real refScale(const RefSphere& s) { return maxR(maxAbs(s.c), s.r); }

// ---------------------------------------------------------------------------------------------

RefDisk refDisk(const Vec3& c, const Vec3& n, float r) { return {toV3(c), normalizeR(toV3(n)), Real(r)}; }

RefHit refIntersect(const RefDisk& s, const RefRay& ray) {
    Candidates cand;
    const Real dn = dot(ray.d, s.n);
    if (dn != 0) {
        const Real t = dot(s.c - ray.o, s.n) / dn;
        const V3 q = ray.o + ray.d * t - s.c;
        if (dot(q, q) <= s.r * s.r) cand.add(t, RefPart::Side);
    }
    RefHit h = closest(cand, ray);
    if (h.hit) h.n = s.n;
    return h;
}

V3 refNormal(const RefDisk& s, RefPart, const V3&) { return s.n; }

Real refDistance(const RefDisk& s, const V3& p) {
    const V3 w = p - s.c;
    const Real z = dot(w, s.n);
    return segmentDistance(lengthR(w - s.n * z), z, 0, 0, s.r, 0);
}

Real refScale(const RefDisk& s) { return maxR(maxAbs(s.c), s.r); }

}  // namespace penumbra::test
