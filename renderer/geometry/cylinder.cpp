#include "geometry/cylinder.h"

#include <cmath>

#include "geometry/shape_validation.h"

namespace penumbra {

namespace {
bool closestCrossing(const Cylinder& c, const Ray& ray, LocalRay& local, AxialCrossing& x) {
    if (!c.local.toLocal(ray, c.boundingRadiusSquared(), local)) return false;
    const Span side = c.sideSpan(local);
    if (side.isEmpty()) return false;
    return firstCrossing(local, side, slabSpan(local, c.halfHeight), c.caps, ray.tMin, ray.tMax, x);
}
}  // namespace

Cylinder Cylinder::make(const Vec3& base, const Vec3& top, float radius, bool caps) {
    const Vec3d b(base), t(top);
    return {ShapeFrame::make((b + t) * 0.5, t - b), 0.5 * length(t - b), radius, caps};
}

Span Cylinder::sideSpan(const LocalRay& ray) const {
    const Vec3d &o = ray.o, &d = ray.d;
    const double r2 = radius * radius;
    const double a = d.x * d.x + d.y * d.y;
    const double c = o.x * o.x + o.y * o.y - r2;
    if (a == 0) return c <= 0 ? Span::everything() : Span::nothing();  // parallel to the axis: the stated policy
    const double bHalf = o.x * d.x + o.y * d.y;
    // Perpendicular offset of the projected ray from the axis at its closest approach.
    const double tMid = -bHalf / a;
    const double gx = o.x + tMid * d.x, gy = o.y + tMid * d.y;
    const double disc = a * (r2 - (gx * gx + gy * gy));
    if (!(disc >= 0)) return Span::nothing();
    Span s;
    stableRoots(a, bHalf, c, disc, s.lo, s.hi);
    return s;
}

bool Cylinder::intersect(const Ray& ray, ShapeHit& hit) const {
    LocalRay lr;
    AxialCrossing x;
    if (!closestCrossing(*this, ray, lr, x)) return false;
    const Vec3d p = lr.at(x.tLocal);
    hit = axialHit(local, x, p, sideNormalAt(p.x, p.y, 1, 0), halfHeight, radius);
    return true;
}

bool Cylinder::occluded(const Ray& ray) const {
    LocalRay lr;
    AxialCrossing x;
    return closestCrossing(*this, ray, lr, x);
}

ShapeSurface Cylinder::surface(const Ray& ray, const ShapeHit& hit) const {
    const AxialPart part = partFromV(hit.v);
    if (part != AxialPart::Side)
        return local.toWorld(capSurfaceLocal(local, errorScale(), hit.u, hit.v, part, halfHeight, radius, 1, 0),
                             errorScale(), ray.d);
    double cx, cy;
    circleFromU(hit.u, cx, cy);
    const Vec3d n(cx, cy, 0);
    LocalSurface s;
    s.p = {cx * radius, cy * radius, sideZ(hit.v, halfHeight)};
    s.p.z = sideZInside(local, errorScale(), s.p, n, halfHeight);
    s.n = n;
    s.dpdu = Vec3d(-s.p.y, s.p.x, 0) * (2 * M_PI);
    s.dpdv = {0, 0, 2 * halfHeight};
    s.u = hit.u;
    s.v = hit.v;
    return local.toWorld(s, errorScale(), ray.d);
}

std::string validateCylinder(const Vec3& base, const Vec3& top, float radius) {
    for (const std::string& e :
         {checkShapePoint("base", base), checkShapePoint("top", top), checkDistinctPoints("base", "top", base, top),
          checkShapeRadius("radius", radius, false)})
        if (!e.empty()) return e;
    return {};
}

}  // namespace penumbra
