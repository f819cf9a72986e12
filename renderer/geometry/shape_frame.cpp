#include "geometry/shape_frame.h"

#include <cfloat>
#include <algorithm>
#include <cmath>

#include "math/float_error.h"

namespace penumbra {

namespace {

constexpr float kTwoPi = 6.28318530717958647692f;
constexpr float kInvTwoPi = 0.15915494309189533577f;

Vec3d toLocalExact(const Frame& f, const Vec3d& v) {
    return {dot(v, Vec3d(f.s)), dot(v, Vec3d(f.t)), dot(v, Vec3d(f.n))};
}

}  // namespace

ShapeFrame ShapeFrame::make(const Vec3d& centre, const Vec3d& axis) {
    // Built in double and rounded per component, so the float frame is orthonormal to half an ulp.
    const FrameT<double> fd = FrameT<double>::fromNormal(normalize(axis));
    return {centre, Frame{Vec3(fd.s), Vec3(fd.t), Vec3(fd.n)}};
}

ShapeFrame ShapeFrame::worldAxes(const Vec3d& centre) {
    return {centre, Frame{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)}};
}

bool ShapeFrame::toLocal(const Ray& ray, LocalRay& out) const {
    if (!isFinite(ray.o) || !isFinite(ray.d)) return false;
    // Zero or denormal direction (a flushed-to-zero thread would see zero anyway).
    if (maxComponent(abs(ray.d)) < FLT_MIN) return false;
    const Vec3d d(ray.d);
    const double length = std::sqrt(dot(d, d));
    const Vec3d dHat = d / length;
    const Vec3d f = Vec3d(ray.o) - centre;
    const double tShift = -dot(f, dHat);
    const Vec3 o(toLocalExact(frame, f + dHat * tShift));
    if (!isFinite(o)) return false;
    out = {o, Vec3(toLocalExact(frame, dHat)), tShift, length};
    return true;
}

Vec3d ShapeFrame::pointToWorldExact(const Vec3d& p) const {
    return centre + Vec3d(frame.s) * p.x + Vec3d(frame.t) * p.y + Vec3d(frame.n) * p.z;
}

ShapeSurface ShapeFrame::toWorld(const LocalSurface& s, float errorScale, const Vec3& rayDirection) const {
    ShapeSurface w;
    w.p = pointToWorld(s.p);
    // Rounding p to float costs half an ulp per axis (gamma(1)·|p|); the rest is local.
    w.pError = abs(w.p) * gamma(1) + Vec3(1, 1, 1) * (errorScale * gamma(kShapeLocalErrorTerms));
    const Vec3d nd = Vec3d(frame.s) * double(s.n.x) + Vec3d(frame.t) * double(s.n.y) + Vec3d(frame.n) * double(s.n.z);
    w.n = Vec3(normalize(nd));
    w.dpdu = vectorToWorld(s.dpdu);
    w.dpdv = vectorToWorld(s.dpdv);
    w.u = s.u;
    w.v = s.v;
    w.inside = dot(rayDirection, w.n) > 0;
    return w;
}

float azimuthU(float x, float y) {
    float phi = std::atan2(y, x);
    if (phi < 0) phi += kTwoPi;
    return std::fmin(phi * kInvTwoPi, 0x1.fffffep-1f);  // 2π - ε may round up to 1
}

void radialUnit(float x, float y, float& cx, float& cy) {
    const float rho = std::sqrt(x * x + y * y);
    cx = 1;
    cy = 0;
    if (rho > 0) {
        cx = x / rho;
        cy = y / rho;
    }
}

Vec3d circleHalfExtent(const Vec3d& n) {
    return {std::sqrt(n.y * n.y + n.z * n.z), std::sqrt(n.z * n.z + n.x * n.x), std::sqrt(n.x * n.x + n.y * n.y)};
}

Bounds3 roundOutward(const Vec3d& lo, const Vec3d& hi, float errorScale) {
    Bounds3 b;
    for (int i = 0; i < 3; ++i) {
        const double margin = gamma(1) * std::max(std::abs(lo[i]), std::abs(hi[i])) + gamma(kShapeLocalErrorTerms) * errorScale;
        b.lo[i] = nextFloatDown(float(lo[i] - margin));
        b.hi[i] = nextFloatUp(float(hi[i] + margin));
    }
    return b;
}

}  // namespace penumbra
