#include "geometry/disk.h"

#include <algorithm>
#include <cmath>

#include "geometry/shape_validation.h"

namespace penumbra {

namespace {
// The crossing of the plane z = 0 inside the radius with tMin < t < tMax; p is the local point.
bool closestCrossing(const Disk& disk, const Ray& ray, Vec3d& p, float& t) {
    LocalRay lr;
    if (!disk.local.toLocal(ray, disk.radius * disk.radius, lr) || lr.d.z == 0) return false;
    const double tLocal = -lr.o.z / lr.d.z;
    p = {lr.o.x + tLocal * lr.d.x, lr.o.y + tLocal * lr.d.y, 0};
    if (!(p.x * p.x + p.y * p.y <= disk.radius * disk.radius)) return false;
    t = lr.worldT(tLocal);
    return t > ray.tMin && t < ray.tMax;
}
}  // namespace

Disk Disk::make(const Vec3& centre, const Vec3& normal, float radius) {
    return {ShapeFrame::make(Vec3d(centre), Vec3d(normal)), radius};
}

Bounds3 Disk::bounds() const {
    const Vec3d e = circleHalfExtent(local.frame.n) * radius;
    return roundOutward(local.centre - e, local.centre + e, radius);
}

bool Disk::intersect(const Ray& ray, ShapeHit& hit) const {
    Vec3d p;
    float t;
    if (!closestCrossing(*this, ray, p, t)) return false;
    hit = {t, Vec3(local.frame.n), azimuthU(p.x, p.y),
           float(1 - std::min(std::sqrt(p.x * p.x + p.y * p.y) / radius, 1.0))};
    return true;
}

bool Disk::occluded(const Ray& ray) const {
    Vec3d p;
    float t;
    return closestCrossing(*this, ray, p, t);
}

ShapeSurface Disk::surface(const Ray& ray, const ShapeHit& hit) const {
    double cx, cy;
    circleFromU(hit.u, cx, cy);
    const double rho = std::clamp(1 - double(hit.v), 0.0, 1.0) * radius;
    LocalSurface s;
    s.p = {cx * rho, cy * rho, 0};
    s.n = {0, 0, 1};
    s.dpdu = Vec3d(-s.p.y, s.p.x, 0) * (2 * M_PI);
    s.dpdv = Vec3d(cx, cy, 0) * -radius;
    s.u = hit.u;
    s.v = hit.v;
    ShapeSurface w = local.toWorld(s, radius, ray.d);
    w.inside = false;
    return w;
}

std::string validateDisk(const Vec3& centre, const Vec3& normal, float radius) {
    for (const std::string& e : {checkShapePoint("center", centre), checkShapeDirection("normal", normal),
                                 checkShapeRadius("radius", radius, false)})
        if (!e.empty()) return e;
    return {};
}

}  // namespace penumbra
