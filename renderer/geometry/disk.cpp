#include "geometry/disk.h"

#include <algorithm>
#include <cmath>

#include "geometry/shape_validation.h"

namespace penumbra {

namespace {
constexpr float kTwoPi = 6.28318530717958647692f;

// The crossing of the plane z = 0 inside the radius with tMin < t < tMax; p is the local point.
bool closestCrossing(const Disk& disk, const Ray& ray, Vec3& p, float& t) {
    LocalRay lr;
    if (!disk.local.toLocal(ray, lr) || lr.d.z == 0) return false;
    const float tLocal = -lr.o.z / lr.d.z;
    p = {lr.o.x + tLocal * lr.d.x, lr.o.y + tLocal * lr.d.y, 0};
    if (!(p.x * p.x + p.y * p.y <= disk.radius2)) return false;
    t = lr.worldT(tLocal);
    return t > ray.tMin && t < ray.tMax;
}
}  // namespace

Disk Disk::make(const Vec3& centre, const Vec3& normal, float radius) {
    return {ShapeFrame::make(Vec3d(centre), Vec3d(normal)), radius, radius * radius};
}

Bounds3 Disk::bounds() const {
    const Vec3d e = circleHalfExtent(Vec3d(local.frame.n)) * double(radius);
    return roundOutward(local.centre - e, local.centre + e, radius);
}

bool Disk::intersect(const Ray& ray, ShapeHit& hit) const {
    Vec3 p;
    float t;
    if (!closestCrossing(*this, ray, p, t)) return false;
    hit = {t, local.frame.n, azimuthU(p.x, p.y), 1 - std::fmin(std::sqrt(p.x * p.x + p.y * p.y) / radius, 1.0f)};
    return true;
}

bool Disk::occluded(const Ray& ray) const {
    Vec3 p;
    float t;
    return closestCrossing(*this, ray, p, t);
}

ShapeSurface Disk::surface(const Ray& ray, const ShapeHit& hit) const {
    LocalRay lr;
    if (!local.toLocal(ray, lr)) return {};  // not a ray intersect() could have hit
    const Vec3 q = lr.at(lr.localT(hit.t));
    float cx, cy;
    radialUnit(q.x, q.y, cx, cy);
    const float rho = std::fmin(std::sqrt(q.x * q.x + q.y * q.y), radius);  // onto the plane, inside the rim
    LocalSurface s;
    s.p = {cx * rho, cy * rho, 0};
    s.n = {0, 0, 1};
    s.dpdu = Vec3(-s.p.y, s.p.x, 0) * kTwoPi;
    s.dpdv = Vec3(cx, cy, 0) * -radius;
    s.u = azimuthU(cx, cy);
    s.v = 1 - rho / radius;
    ShapeSurface w = local.toWorld(s, radius, ray.d);
    w.inside = false;
    return w;
}

std::string validateDisk(const Vec3& centre, const Vec3& normal, float radius) {
    for (const std::string& e :
         {checkShapePoint("center", centre), checkShapeDirection("normal", normal), checkShapeRadius("radius", radius, false)})
        if (!e.empty()) return e;
    return {};
}

}  // namespace penumbra
