#include "geometry/shape_frame.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "math/float_error.h"

namespace penumbra {

ShapeFrame ShapeFrame::make(const Vec3d& centre, const Vec3d& axis) {
    return {centre, FrameT<double>::fromNormal(normalize(axis))};
}

ShapeFrame ShapeFrame::worldAxes(const Vec3d& centre) { return {centre, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; }

bool ShapeFrame::toLocal(const Ray& ray, double radiusSquared, LocalRay& out) const {
    if (!isFinite(ray.o) || !isFinite(ray.d)) return false;
    // Zero or denormal direction (a flushed-to-zero thread would see zero anyway).
    if (maxComponent(abs(ray.d)) < FLT_MIN) return false;
    const Vec3d d(ray.d);
    const double length = std::sqrt(dot(d, d));
    const Vec3d dHat = d * (1 / length);
    const Vec3d f = Vec3d(ray.o) - centre;
    const double tShift = -dot(f, dHat);
    const Vec3d closest = f + dHat * tShift;
    if (!(dot(closest, closest) <= radiusSquared * (1 + 1e-9))) return false;
    out = {frame.toLocal(closest), frame.toLocal(dHat), tShift, length};
    return true;
}

Vec3 ShapeFrame::pointError(const Vec3& p, double errorScale) {
    // Rounding p to float costs half an ulp per axis (gamma(1)·|p|); the rest is local.
    return abs(p) * gamma(1) + Vec3(1, 1, 1) * float(errorScale * kShapeLocalError);
}

double ShapeFrame::edgeMargin(const Vec3& pWorld, double errorScale, const Vec3d& m, const Vec3d& n) const {
    const Vec3d e(pointError(pWorld, errorScale));
    return 4 * dot(abs(frame.fromLocal(m)), e) + std::abs(dot(m, n)) * dot(abs(frame.fromLocal(n)), e);
}

ShapeSurface ShapeFrame::toWorld(const LocalSurface& s, double errorScale, const Vec3& rayDirection) const {
    ShapeSurface w;
    w.p = Vec3(pointToWorld(s.p));
    w.pError = pointError(w.p, errorScale);
    w.n = Vec3(normalize(frame.fromLocal(s.n)));
    w.dpdu = vectorToWorld(s.dpdu);
    w.dpdv = vectorToWorld(s.dpdv);
    w.u = s.u;
    w.v = s.v;
    w.inside = dot(rayDirection, w.n) > 0;
    return w;
}

float azimuthU(double x, double y) {
    double u = std::atan2(y, x) * (0.5 / M_PI);
    if (u < 0) u += 1;
    return std::fmin(float(u), 0x1.fffffep-1f);  // 1 - 2^-54 rounds up to 1
}

void circleFromU(float u, double& cx, double& cy) {
    // Reduced to the nearest quarter turn first (exact in double), so that u = 0, 1/4, 1/2, 3/4
    // give exactly (±1, 0), (0, ±1) and the rest is as accurate as cos and sin near 0.
    const double quarter = std::nearbyint(4 * double(u));
    const double phi = 2 * M_PI * (double(u) - quarter / 4);
    const double c = std::cos(phi), s = std::sin(phi);
    switch (int(quarter) & 3) {
        case 0:
            cx = c;
            cy = s;
            break;
        case 1:
            cx = -s;
            cy = c;
            break;
        case 2:
            cx = -c;
            cy = -s;
            break;
        default:
            cx = s;
            cy = -c;
            break;
    }
}

Vec3d circleHalfExtent(const Vec3d& n) {
    return {std::sqrt(n.y * n.y + n.z * n.z), std::sqrt(n.z * n.z + n.x * n.x), std::sqrt(n.x * n.x + n.y * n.y)};
}

Bounds3 roundOutward(const Vec3d& lo, const Vec3d& hi, double errorScale) {
    Bounds3 b;
    for (int i = 0; i < 3; ++i) {
        const double margin = gamma(1) * std::max(std::abs(lo[i]), std::abs(hi[i])) + kShapeLocalError * errorScale;
        b.lo[i] = nextFloatDown(float(lo[i] - margin));
        b.hi[i] = nextFloatUp(float(hi[i] + margin));
    }
    return b;
}

}  // namespace penumbra
