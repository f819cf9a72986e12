#include "geometry/cylinder.h"

#include <cmath>

#include "geometry/shape_validation.h"

namespace penumbra {

namespace {
constexpr float kTwoPi = 6.28318530717958647692f;

bool closestCrossing(const Cylinder& c, const Ray& ray, LocalRay& local, AxialCrossing& x) {
    if (!c.local.toLocal(ray, local)) return false;
    return firstCrossing(local, c.sideSpan(local), slabSpan(local, c.halfHeight), c.caps, ray.tMin, ray.tMax, x);
}
}  // namespace

Cylinder Cylinder::make(const Vec3& base, const Vec3& top, float radius, bool caps) {
    const Vec3d b(base), t(top);
    Cylinder c;
    c.local = ShapeFrame::make((b + t) * 0.5, t - b);
    c.halfHeight = float(0.5 * length(t - b));
    c.radius = radius;
    c.radius2 = radius * radius;
    c.caps = caps;
    return c;
}

Span Cylinder::sideSpan(const LocalRay& ray) const {
    const Vec3 &o = ray.o, &d = ray.d;
    const float a = d.x * d.x + d.y * d.y;
    const float c = o.x * o.x + o.y * o.y - radius2;
    if (a == 0) return c <= 0 ? Span::everything() : Span::nothing();  // parallel to the axis: the stated policy
    const float bHalf = o.x * d.x + o.y * d.y;
    // Perpendicular offset of the projected ray from the axis at its closest approach.
    const float tMid = -bHalf / a;
    const float gx = o.x + tMid * d.x, gy = o.y + tMid * d.y;
    const float disc = a * (radius2 - (gx * gx + gy * gy));
    if (!(disc >= 0)) return Span::nothing();
    Span s;
    stableRoots(a, bHalf, c, disc, s.lo, s.hi);
    return s;
}

bool Cylinder::intersect(const Ray& ray, ShapeHit& hit) const {
    LocalRay lr;
    AxialCrossing x;
    if (!closestCrossing(*this, ray, lr, x)) return false;
    const Vec3 p = lr.at(x.tLocal);
    if (x.part == AxialPart::Side) {
        hit = {x.t, local.vectorToWorld(sideNormalLocal(p.x, p.y, 1, 0)), azimuthU(p.x, p.y), sideV(p.z, halfHeight)};
    } else {
        const float rho = std::sqrt(p.x * p.x + p.y * p.y);
        hit = {x.t, local.vectorToWorld(capNormalLocal(x.part)), azimuthU(p.x, p.y), capV(x.part, rho, radius)};
    }
    return true;
}

bool Cylinder::occluded(const Ray& ray) const {
    LocalRay lr;
    AxialCrossing x;
    return closestCrossing(*this, ray, lr, x);
}

ShapeSurface Cylinder::surface(const Ray& ray, const ShapeHit& hit) const {
    LocalRay lr;
    if (!local.toLocal(ray, lr)) return {};  // not a ray intersect() could have hit
    const Vec3 p = lr.at(lr.localT(hit.t));
    const AxialPart part = partFromV(hit.v);
    if (part != AxialPart::Side) return local.toWorld(capSurfaceLocal(p, part, halfHeight, radius), errorScale(), ray.d);

    // Radially back onto x² + y² = r², and into the height of the side.
    const Vec3 n = sideNormalLocal(p.x, p.y, 1, 0);
    LocalSurface s;
    s.p = {n.x * radius, n.y * radius, std::fmin(std::fmax(p.z, -halfHeight), halfHeight)};
    s.n = n;
    s.dpdu = Vec3(-s.p.y, s.p.x, 0) * kTwoPi;
    s.dpdv = {0, 0, 2 * halfHeight};
    s.u = azimuthU(n.x, n.y);
    s.v = sideV(s.p.z, halfHeight);
    return local.toWorld(s, errorScale(), ray.d);
}

std::string validateCylinder(const Vec3& base, const Vec3& top, float radius) {
    for (const std::string& e : {checkShapePoint("base", base), checkShapePoint("top", top),
                                 checkDistinctPoints("base", "top", base, top), checkShapeRadius("radius", radius, false)})
        if (!e.empty()) return e;
    return {};
}

}  // namespace penumbra
