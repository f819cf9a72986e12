#include "geometry/sphere.h"

#include <algorithm>
#include <cmath>

#include "geometry/shape_validation.h"

namespace penumbra {

namespace {
// The first end of the ball's span with tMin < t < tMax.
bool closestCrossing(const Sphere& sphere, const Ray& ray, LocalRay& local, double& tLocal, float& t) {
    if (!sphere.local.toLocal(ray, INFINITY, local)) return false;
    const Span s = sphere.span(local);
    if (s.isEmpty()) return false;
    for (const double x : {s.lo, s.hi}) {
        t = local.worldT(x);
        if (t > ray.tMin && t < ray.tMax) {
            tLocal = x;
            return true;
        }
    }
    return false;
}
}  // namespace

Sphere Sphere::make(const Vec3& centre, float radius) { return {ShapeFrame::worldAxes(Vec3d(centre)), radius}; }

Bounds3 Sphere::bounds() const {
    const Vec3d r(radius, radius, radius);
    return roundOutward(local.centre - r, local.centre + r, radius);
}

Span Sphere::span(const LocalRay& ray) const {
    const Vec3d &o = ray.o, &d = ray.d;
    const double r2 = radius * radius;
    const double a = dot(d, d);      // 1 up to rounding; kept so the roots stay those of this equation
    const double bHalf = dot(o, d);  // ~0: o is already the closest point, this is its residue
    const double c = dot(o, o) - r2;
    const Vec3d g = o + d * (-bHalf / a);
    const double disc = a * (r2 - dot(g, g));
    if (!(disc >= 0)) return Span::nothing();
    Span s;
    stableRoots(a, bHalf, c, disc, s.lo, s.hi);
    return s;
}

bool Sphere::intersect(const Ray& ray, ShapeHit& hit) const {
    LocalRay lr;
    double tLocal;
    float t;
    if (!closestCrossing(*this, ray, lr, tLocal, t)) return false;
    const Vec3d p = lr.at(tLocal);
    hit = {t, Vec3(p / radius), azimuthU(p.z, p.x), float(std::atan2(std::sqrt(p.x * p.x + p.z * p.z), -p.y) / M_PI)};
    return true;
}

bool Sphere::occluded(const Ray& ray) const {
    LocalRay lr;
    double tLocal;
    float t;
    return closestCrossing(*this, ray, lr, tLocal, t);
}

ShapeSurface Sphere::surface(const Ray& ray, const ShapeHit& hit) const {
    double cosPhi, sinPhi;
    circleFromU(hit.u, cosPhi, sinPhi);
    double cosTheta, sinTheta;
    circleFromU(0.5f * hit.v, cosTheta, sinTheta);  // θ = πv, exact at the poles and the equator
    LocalSurface s;
    s.n = {sinTheta * sinPhi, -cosTheta, sinTheta * cosPhi};
    s.p = s.n * radius;
    s.u = hit.u;
    s.v = hit.v;
    s.dpdu = Vec3d(s.p.z, 0, -s.p.x) * (2 * M_PI);
    s.dpdv = Vec3d(-s.p.y * sinPhi, sinTheta * radius, -s.p.y * cosPhi) * M_PI;
    return local.toWorld(s, radius, ray.d);
}

std::string validateSphere(const Vec3& centre, float radius) {
    for (const std::string& e : {checkShapePoint("center", centre), checkShapeRadius("radius", radius, false)})
        if (!e.empty()) return e;
    return {};
}

}  // namespace penumbra
