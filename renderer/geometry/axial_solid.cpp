#include "geometry/axial_solid.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

SlabSpan slabSpan(const LocalRay& ray, double halfHeight) {
    const double oz = ray.o.z, dz = ray.d.z;
    if (dz == 0) {
        const Span s = std::abs(oz) <= halfHeight ? Span::everything() : Span::nothing();
        return {s, AxialPart::BaseCap, AxialPart::TopCap};
    }
    const double invDz = 1 / dz;
    const double tBase = (-halfHeight - oz) * invDz, tTop = (halfHeight - oz) * invDz;
    if (dz > 0) return {{tBase, tTop}, AxialPart::BaseCap, AxialPart::TopCap};
    return {{tTop, tBase}, AxialPart::TopCap, AxialPart::BaseCap};
}

bool firstCrossing(const LocalRay& ray, const Span& side, const SlabSpan& slab, bool caps, float tMin, float tMax,
                   AxialCrossing& out) {
    AxialCrossing candidate[2];
    int count = 0;
    if (caps) {
        // Written so that a NaN end of `side` makes enter or exit NaN and the test below fail.
        const bool capEnters = slab.span.lo >= side.lo;
        const bool capExits = slab.span.hi <= side.hi;
        const double enter = capEnters ? slab.span.lo : side.lo;
        const double exit = capExits ? slab.span.hi : side.hi;
        if (!(enter <= exit)) return false;
        candidate[count++] = {enter, 0, capEnters ? slab.enterCap : AxialPart::Side};
        candidate[count++] = {exit, 0, capExits ? slab.exitCap : AxialPart::Side};
    } else {
        if (side.isEmpty()) return false;
        if (side.lo >= slab.span.lo && side.lo <= slab.span.hi) candidate[count++] = {side.lo, 0, AxialPart::Side};
        if (side.hi >= slab.span.lo && side.hi <= slab.span.hi) candidate[count++] = {side.hi, 0, AxialPart::Side};
    }
    for (int i = 0; i < count; ++i) {
        const float t = ray.worldT(candidate[i].tLocal);
        if (t > tMin && t < tMax) {
            out = candidate[i];
            out.t = t;
            return true;
        }
    }
    return false;
}

float sideV(double z, double halfHeight) { return float(std::clamp((z + halfHeight) / (2 * halfHeight), 0.0, 1.0)); }

float capV(AxialPart cap, double rho, double capRadius) {
    const double f = capRadius > 0 ? std::min(rho / capRadius, 1.0) : 0.0;
    return float(cap == AxialPart::BaseCap ? f - 2 : 3 - f);
}

Vec3d sideNormalAt(double x, double y, double cosSlope, double sinSlope) {
    const double rho = std::sqrt(x * x + y * y);
    return rho > 0 ? sideNormalLocal(x / rho, y / rho, cosSlope, sinSlope) : sideNormalLocal(1, 0, cosSlope, sinSlope);
}

namespace {
// Never move a rebuilt point by more than a quarter of its face: past that the face is too thin
// for its float coordinates to keep anything inside.
double limitedMargin(double margin, double faceSize) { return std::min(margin, 0.25 * faceSize); }
}  // namespace

double sideZInside(const ShapeFrame& local, double errorScale, const Vec3d& p, const Vec3d& nSide, double halfHeight) {
    const Vec3d towardCap(0, 0, p.z < 0 ? -1 : 1);
    const double margin =
        limitedMargin(local.edgeMargin(Vec3(local.pointToWorld(p)), errorScale, towardCap, nSide), halfHeight);
    return std::clamp(p.z, -halfHeight + margin, halfHeight - margin);
}

ShapeHit axialHit(const ShapeFrame& local, const AxialCrossing& x, const Vec3d& p, const Vec3d& sideNormal,
                  double halfHeight, double capRadius) {
    const float u = azimuthU(p.x, p.y);
    if (x.part == AxialPart::Side) return {x.t, local.vectorToWorld(sideNormal), u, sideV(p.z, halfHeight)};
    return {x.t, local.vectorToWorld(capNormalLocal(x.part)), u,
            capV(x.part, std::sqrt(p.x * p.x + p.y * p.y), capRadius)};
}

LocalSurface capSurfaceLocal(const ShapeFrame& local, double errorScale, float u, float v, AxialPart cap,
                             double halfHeight, double capRadius, double cosSlope, double sinSlope) {
    double cx, cy;
    circleFromU(u, cx, cy);
    const double z = cap == AxialPart::TopCap ? halfHeight : -halfHeight;
    double rho = std::clamp(cap == AxialPart::BaseCap ? double(v) + 2 : 3 - double(v), 0.0, 1.0) * capRadius;
    // Keep clear of the rim: the side's distance from a cap point is (capRadius − ρ)·cosSlope.
    const Vec3d nSide(cx * cosSlope, cy * cosSlope, -sinSlope), nCap = capNormalLocal(cap);
    const Vec3 pRim(local.pointToWorld({cx * capRadius, cy * capRadius, z}));
    const double margin = limitedMargin(local.edgeMargin(pRim, errorScale, nSide, nCap) / cosSlope, capRadius);
    rho = std::min(rho, capRadius - margin);
    const double dRhoDv = cap == AxialPart::BaseCap ? capRadius : -capRadius;
    LocalSurface s;
    s.p = {cx * rho, cy * rho, z};
    s.n = nCap;
    s.dpdu = Vec3d(-s.p.y, s.p.x, 0) * (2 * M_PI);
    s.dpdv = Vec3d(cx, cy, 0) * dRhoDv;
    s.u = u;
    s.v = v;
    return s;
}

Bounds3 frustumBounds(const ShapeFrame& local, double halfHeight, double rBase, double rTop) {
    // The stored solid: axis frame.n through the centre, ends at ±halfHeight.
    const Vec3d& a = local.frame.n;
    const Vec3d pBase = local.centre - a * halfHeight, pTop = local.centre + a * halfHeight;
    const Vec3d e = circleHalfExtent(a);
    return roundOutward(min(pBase - e * rBase, pTop - e * rTop), max(pBase + e * rBase, pTop + e * rTop),
                        halfHeight + std::max(rBase, rTop));
}

}  // namespace penumbra
