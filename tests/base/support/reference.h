// Ground truth for the analytic-shape tests, in binary128 (__float128, 113-bit significand).
// Textbook formulas — the plain quadratic, each surface tested on its own, caps as planes — are
// evaluated on the *float* inputs converted exactly, so what a test measures is the error of the
// float code under test, not input rounding. No code of renderer/geometry is used here: at 1e5
// from the origin the textbook b² − ac loses ~70 of binary128's 113 bits and keeps plenty.
#pragma once

#include "geometry/ray.h"
#include "math/vec3.h"

namespace penumbra::test {

using Real = __float128;
using V3 = Vec3T<Real>;

Real sqrtR(Real x);
inline Real absR(Real x) { return x < 0 ? -x : x; }
inline Real lengthR(const V3& v) { return sqrtR(dot(v, v)); }
inline V3 normalizeR(const V3& v) { return v / lengthR(v); }
inline V3 toV3(const Vec3& v) { return V3(v); }
inline Vec3T<long double> toLD(const V3& v) { return {(long double)v.x, (long double)v.y, (long double)v.z}; }

// A ray in binary128; t is in units of |d| as in penumbra::Ray.
struct RefRay {
    V3 o, d;
    Real tMin, tMax;
};
RefRay toRef(const Ray& r);

enum class RefPart { None, Side, BaseCap, TopCap };

struct RefHit {
    bool hit = false;
    Real t = 0;
    V3 p;  // o + t·d
    V3 n;  // outward unit normal of the part hit (zero where it is undefined: a cone's apex)
    RefPart part = RefPart::None;
};

// Frustum with radius r0 at base and r1 at top (r0 == r1: a cylinder), with or without caps.
struct RefFrustum {
    V3 base, top;
    Real r0, r1;
    bool caps;
};
RefFrustum refFrustum(const Vec3& base, const Vec3& top, float r0, float r1, bool caps);
RefHit refIntersect(const RefFrustum& k, const RefRay& ray);
V3 refNormal(const RefFrustum& k, RefPart part, const V3& p);  // zero vector where undefined
Real refDistance(const RefFrustum& k, const V3& p);            // distance from p to the surface
Real refScale(const RefFrustum& k);                            // largest coordinate or radius

struct RefSphere {
    V3 c;
    Real r;
};
RefSphere refSphere(const Vec3& c, float r);
RefHit refIntersect(const RefSphere& s, const RefRay& ray);
V3 refNormal(const RefSphere& s, RefPart part, const V3& p);
Real refDistance(const RefSphere& s, const V3& p);
Real refScale(const RefSphere& s);

struct RefDisk {
    V3 c, n;  // n unit
    Real r;
};
RefDisk refDisk(const Vec3& c, const Vec3& n, float r);
RefHit refIntersect(const RefDisk& s, const RefRay& ray);
V3 refNormal(const RefDisk& s, RefPart part, const V3& p);
Real refDistance(const RefDisk& s, const V3& p);
Real refScale(const RefDisk& s);

}  // namespace penumbra::test
