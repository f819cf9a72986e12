#include "geometry/cone.h"

#include <cmath>
#include <limits>

#include "geometry/shape_validation.h"

namespace penumbra {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

bool closestCrossing(const Cone& k, const Ray& ray, LocalRay& local, AxialCrossing& x) {
    if (!k.local.toLocal(ray, k.boundingRadiusSquared(), local)) return false;
    const Span side = k.sideSpan(local);
    if (side.isEmpty()) return false;
    return firstCrossing(local, side, slabSpan(local, k.halfHeight), k.caps, ray.tMin, ray.tMax, x);
}
}  // namespace

Cone Cone::make(const Vec3& base, const Vec3& top, float baseRadius, float topRadius, bool caps) {
    const Vec3d b(base), t(top);
    Cone k;
    k.local = ShapeFrame::make((b + t) * 0.5, t - b);
    k.halfHeight = 0.5 * length(t - b);
    k.baseRadius = baseRadius;
    k.topRadius = topRadius;
    k.rMid = 0.5 * (k.baseRadius + k.topRadius);
    k.slope = (k.topRadius - k.baseRadius) / (2 * k.halfHeight);
    k.cosSlope = 1 / std::sqrt(1 + k.slope * k.slope);
    k.sinSlope = k.slope * k.cosSlope;
    k.caps = caps;
    return k;
}

Span Cone::sideSpan(const LocalRay& ray) const {
    const Vec3d &o = ray.o, &d = ray.d;
    const double h0 = rMid + slope * o.z;  // signed cone radius at the origin's height
    const double dh = slope * d.z;         // its rate of change along the ray
    const double a = d.x * d.x + d.y * d.y - dh * dh;
    const double bHalf = o.x * d.x + o.y * d.y - h0 * dh;
    const double c = o.x * o.x + o.y * o.y - h0 * h0;
    if (a == 0 && bHalf == 0) return c <= 0 ? Span::everything() : Span::nothing();

    double disc = bHalf * bHalf - a * c;
    if (a != 0) {
        // The quadric at the vertex of the ray's parabola: disc = −a·Q(t_mid). Its terms are the
        // size of the shape unless t_mid is far off (a ray nearly along a generator); take the
        // form whose terms, and so whose rounding, are smaller.
        const double tMid = -bHalf / a;
        const double mx = o.x + tMid * d.x, my = o.y + tMid * d.y, hm = h0 + tMid * dh;
        const double rho2 = mx * mx + my * my, hm2 = hm * hm;
        if (std::abs(a) * (rho2 + hm2) < bHalf * bHalf + std::abs(a * c)) disc = -a * (rho2 - hm2);
    }
    if (!(disc >= 0)) {
        if (!(a < 0)) return Span::nothing();
        disc = 0;  // a steep line always meets the double cone; this is rounding at the apex
    }
    Span s;
    stableRoots(a, bHalf, c, disc, s.lo, s.hi);
    if (a >= 0) return s;
    // Steeper than the side: inside before lo in one nappe and after hi in the other. The frustum's
    // nappe is the one where the signed radius is positive, i.e. where it grows along the ray.
    return dh > 0 ? Span{s.hi, kInf} : Span{-kInf, s.lo};
}

bool Cone::intersect(const Ray& ray, ShapeHit& hit) const {
    LocalRay lr;
    AxialCrossing x;
    if (!closestCrossing(*this, ray, lr, x)) return false;
    const Vec3d p = lr.at(x.tLocal);
    hit = axialHit(local, x, p, sideNormalAt(p.x, p.y, cosSlope, sinSlope), halfHeight, capRadius(x.part));
    return true;
}

bool Cone::occluded(const Ray& ray) const {
    LocalRay lr;
    AxialCrossing x;
    return closestCrossing(*this, ray, lr, x);
}

ShapeSurface Cone::surface(const Ray& ray, const ShapeHit& hit) const {
    const AxialPart part = partFromV(hit.v);
    if (part != AxialPart::Side)
        return local.toWorld(
            capSurfaceLocal(local, errorScale(), hit.u, hit.v, part, halfHeight, capRadius(part), cosSlope, sinSlope),
            errorScale(), ray.d);
    double cx, cy;
    circleFromU(hit.u, cx, cy);
    const Vec3d n = sideNormalLocal(cx, cy, cosSlope, sinSlope);
    const double z0 = sideZ(hit.v, halfHeight);
    const double r0 = std::fmax(rMid + slope * z0, 0.0);
    const double z = sideZInside(local, errorScale(), {cx * r0, cy * r0, z0}, n, halfHeight);
    const double r = std::fmax(rMid + slope * z, 0.0);  // the radius there (z moves only next to a rim)
    LocalSurface s;
    s.p = {cx * r, cy * r, z};
    s.n = n;
    s.dpdu = Vec3d(-s.p.y, s.p.x, 0) * (2 * M_PI);
    s.dpdv = Vec3d(slope * cx, slope * cy, 1) * (2 * halfHeight);
    s.u = hit.u;
    s.v = hit.v;
    return local.toWorld(s, errorScale(), ray.d);
}

std::string validateCone(const Vec3& base, const Vec3& top, float baseRadius, float topRadius) {
    for (const std::string& e :
         {checkShapePoint("base", base), checkShapePoint("top", top), checkDistinctPoints("base", "top", base, top),
          checkShapeRadius("base_radius", baseRadius, true), checkShapeRadius("top_radius", topRadius, true)})
        if (!e.empty()) return e;
    if (baseRadius == 0 && topRadius == 0)
        return "base_radius and top_radius must not both be 0 (that is a line, not a cone)";
    return {};
}

}  // namespace penumbra
