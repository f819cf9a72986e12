#include "geometry/cone.h"

#include <cmath>
#include <limits>

#include "geometry/shape_validation.h"

namespace penumbra {

namespace {
constexpr float kTwoPi = 6.28318530717958647692f;
constexpr float kInf = std::numeric_limits<float>::infinity();

bool closestCrossing(const Cone& k, const Ray& ray, LocalRay& local, AxialCrossing& x) {
    if (!k.local.toLocal(ray, local)) return false;
    return firstCrossing(local, k.sideSpan(local), slabSpan(local, k.halfHeight), k.caps, ray.tMin, ray.tMax, x);
}
}  // namespace

Cone Cone::make(const Vec3& base, const Vec3& top, float baseRadius, float topRadius, bool caps) {
    const Vec3d b(base), t(top);
    const double halfHeight = 0.5 * length(t - b);
    const double slope = (double(topRadius) - double(baseRadius)) / (2 * halfHeight);
    const double cosSlope = 1 / std::sqrt(1 + slope * slope);
    Cone k;
    k.local = ShapeFrame::make((b + t) * 0.5, t - b);
    k.halfHeight = float(halfHeight);
    k.baseRadius = baseRadius;
    k.topRadius = topRadius;
    k.rMid = float(0.5 * (double(baseRadius) + double(topRadius)));
    k.slope = float(slope);
    k.cosSlope = float(cosSlope);
    k.sinSlope = float(slope * cosSlope);
    k.caps = caps;
    return k;
}

Span Cone::sideSpan(const LocalRay& ray) const {
    const Vec3 &o = ray.o, &d = ray.d;
    const float h0 = rMid + slope * o.z;  // signed cone radius at the origin's height
    const float dh = slope * d.z;         // its rate of change along the ray
    const float a = d.x * d.x + d.y * d.y - dh * dh;
    const float bHalf = o.x * d.x + o.y * d.y - h0 * dh;
    const float c = o.x * o.x + o.y * o.y - h0 * h0;
    if (a == 0 && bHalf == 0) return c <= 0 ? Span::everything() : Span::nothing();

    float disc = bHalf * bHalf - a * c;
    if (a != 0) {
        // The quadric at the vertex of the ray's parabola: disc = −a·Q(t_mid). Its terms are the
        // size of the shape unless t_mid is far off (a ray nearly along a generator); take the
        // form whose terms, and so whose rounding, are smaller.
        const float tMid = -bHalf / a;
        const float mx = o.x + tMid * d.x, my = o.y + tMid * d.y, hm = h0 + tMid * dh;
        const float rho2 = mx * mx + my * my, hm2 = hm * hm;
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
    const Vec3 p = lr.at(x.tLocal);
    if (x.part == AxialPart::Side) {
        const Vec3 n = sideNormalLocal(p.x, p.y, cosSlope, sinSlope);
        hit = {x.t, local.vectorToWorld(n), azimuthU(n.x, n.y), sideV(p.z, halfHeight)};
    } else {
        const float rho = std::sqrt(p.x * p.x + p.y * p.y);
        hit = {x.t, local.vectorToWorld(capNormalLocal(x.part)), azimuthU(p.x, p.y), capV(x.part, rho, capRadius(x.part))};
    }
    return true;
}

bool Cone::occluded(const Ray& ray) const {
    LocalRay lr;
    AxialCrossing x;
    return closestCrossing(*this, ray, lr, x);
}

ShapeSurface Cone::surface(const Ray& ray, const ShapeHit& hit) const {
    LocalRay lr;
    if (!local.toLocal(ray, lr)) return {};  // not a ray intersect() could have hit
    const Vec3 p = lr.at(lr.localT(hit.t));
    const AxialPart part = partFromV(hit.v);
    if (part != AxialPart::Side)
        return local.toWorld(capSurfaceLocal(p, part, halfHeight, capRadius(part)), errorScale(), ray.d);

    // Back onto the side: the nearest point of the generator line ρ = rMid + slope·z in the
    // meridian half-plane through p, kept between the caps.
    float cx, cy;
    radialUnit(p.x, p.y, cx, cy);
    const float rho = std::sqrt(p.x * p.x + p.y * p.y);
    const float z = std::fmin(std::fmax(((rho - rMid) * slope + p.z) * (cosSlope * cosSlope), -halfHeight), halfHeight);
    const float r = std::fmax(rMid + slope * z, 0.0f);
    LocalSurface s;
    s.p = {cx * r, cy * r, z};
    s.n = {cx * cosSlope, cy * cosSlope, -sinSlope};
    s.dpdu = Vec3(-s.p.y, s.p.x, 0) * kTwoPi;
    s.dpdv = Vec3(slope * cx, slope * cy, 1) * (2 * halfHeight);
    s.u = azimuthU(cx, cy);
    s.v = sideV(z, halfHeight);
    return local.toWorld(s, errorScale(), ray.d);
}

std::string validateCone(const Vec3& base, const Vec3& top, float baseRadius, float topRadius) {
    for (const std::string& e :
         {checkShapePoint("base", base), checkShapePoint("top", top), checkDistinctPoints("base", "top", base, top),
          checkShapeRadius("base_radius", baseRadius, true), checkShapeRadius("top_radius", topRadius, true)})
        if (!e.empty()) return e;
    if (baseRadius == 0 && topRadius == 0) return "base_radius and top_radius must not both be 0 (that is a line, not a cone)";
    return {};
}

}  // namespace penumbra
