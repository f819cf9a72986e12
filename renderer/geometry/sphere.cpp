#include "geometry/sphere.h"

#include <algorithm>
#include <cmath>

#include "geometry/shape_validation.h"

namespace penumbra {

namespace {
constexpr float kPi = 3.14159265358979323846f;

// The first end of the ball's span with tMin < t < tMax, as a local t.
bool closestCrossing(const Sphere& sphere, const Ray& ray, LocalRay& local, float& tLocal, float& t) {
    if (!sphere.local.toLocal(ray, local)) return false;
    const Span s = sphere.span(local);
    if (s.isEmpty()) return false;
    for (const float x : {s.lo, s.hi}) {
        t = local.worldT(x);
        if (t > ray.tMin && t < ray.tMax) {
            tLocal = x;
            return true;
        }
    }
    return false;
}
}  // namespace

Sphere Sphere::make(const Vec3& centre, float radius) {
    return {ShapeFrame::worldAxes(Vec3d(centre)), radius, radius * radius};
}

Bounds3 Sphere::bounds() const {
    const Vec3d r(radius, radius, radius);
    return roundOutward(local.centre - r, local.centre + r, radius);
}

Span Sphere::span(const LocalRay& ray) const {
    const Vec3 &o = ray.o, &d = ray.d;
    const float a = dot(d, d);  // 1 up to rounding; kept so the roots stay those of this equation
    const float bHalf = dot(o, d);  // ~0: o is already the closest point, this is its residue
    const float c = dot(o, o) - radius2;
    const Vec3 g = o + d * (-bHalf / a);
    const float disc = a * (radius2 - dot(g, g));
    if (!(disc >= 0)) return Span::nothing();
    Span s;
    stableRoots(a, bHalf, c, disc, s.lo, s.hi);
    return s;
}

bool Sphere::intersect(const Ray& ray, ShapeHit& hit) const {
    LocalRay lr;
    float tLocal, t;
    if (!closestCrossing(*this, ray, lr, tLocal, t)) return false;
    const Vec3 p = lr.at(tLocal);
    const float rXZ = std::sqrt(p.x * p.x + p.z * p.z);
    hit = {t, p / radius, azimuthU(p.z, p.x), std::atan2(rXZ, -p.y) / kPi};
    return true;
}

bool Sphere::occluded(const Ray& ray) const {
    LocalRay lr;
    float tLocal, t;
    return closestCrossing(*this, ray, lr, tLocal, t);
}

ShapeSurface Sphere::surface(const Ray& ray, const ShapeHit& hit) const {
    LocalRay lr;
    if (!local.toLocal(ray, lr)) return {};  // not a ray intersect() could have hit
    const Vec3 q = lr.at(lr.localT(hit.t));
    const float len = length(q);
    LocalSurface s;
    s.n = len > 0 ? q / len : Vec3(0, 1, 0);
    s.p = s.n * radius;  // radially back onto the sphere
    const float rXZ = std::sqrt(s.p.x * s.p.x + s.p.z * s.p.z);
    float cosPhi, sinPhi;
    radialUnit(s.p.z, s.p.x, cosPhi, sinPhi);
    s.u = azimuthU(s.p.z, s.p.x);
    s.v = std::atan2(rXZ, -s.p.y) / kPi;
    s.dpdu = Vec3(s.p.z, 0, -s.p.x) * (2 * kPi);
    s.dpdv = Vec3(-s.p.y * sinPhi, rXZ, -s.p.y * cosPhi) * kPi;
    return local.toWorld(s, radius, ray.d);
}

std::string validateSphere(const Vec3& centre, float radius) {
    for (const std::string& e : {checkShapePoint("center", centre), checkShapeRadius("radius", radius, false)})
        if (!e.empty()) return e;
    return {};
}

}  // namespace penumbra
