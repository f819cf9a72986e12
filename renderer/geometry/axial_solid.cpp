#include "geometry/axial_solid.h"

#include <algorithm>
#include <cmath>

#include "math/float_error.h"

namespace penumbra {

namespace {
constexpr float kTwoPi = 6.28318530717958647692f;
}  // namespace

SlabSpan slabSpan(const LocalRay& ray, float halfHeight) {
    const float oz = ray.o.z, dz = ray.d.z;
    if (dz == 0) {
        const Span s = std::abs(oz) <= halfHeight ? Span::everything() : Span::nothing();
        return {s, AxialPart::BaseCap, AxialPart::TopCap};
    }
    const float tBase = (-halfHeight - oz) / dz, tTop = (halfHeight - oz) / dz;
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
        const float enter = capEnters ? slab.span.lo : side.lo;
        const float exit = capExits ? slab.span.hi : side.hi;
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

float sideV(float z, float halfHeight) { return std::clamp((z + halfHeight) / (2 * halfHeight), 0.0f, 1.0f); }

float capV(AxialPart cap, float rho, float capRadius) {
    const float f = capRadius > 0 ? std::min(rho / capRadius, 1.0f) : 0.0f;
    return cap == AxialPart::BaseCap ? f - 2 : 3 - f;
}

Vec3 sideNormalLocal(float x, float y, float cosSlope, float sinSlope) {
    float cx, cy;
    radialUnit(x, y, cx, cy);
    return {cx * cosSlope, cy * cosSlope, -sinSlope};
}

LocalSurface capSurfaceLocal(const Vec3& p, AxialPart cap, float halfHeight, float capRadius) {
    float x = p.x, y = p.y;
    const float rho = std::sqrt(x * x + y * y);
    float cx, cy;
    radialUnit(x, y, cx, cy);
    if (rho > capRadius) {  // a rim hit rounded just outside: back onto the disk
        x = cx * capRadius;
        y = cy * capRadius;
    }
    const float rv = cap == AxialPart::BaseCap ? capRadius : -capRadius;  // dρ/dv
    LocalSurface s;
    s.p = {x, y, cap == AxialPart::TopCap ? halfHeight : -halfHeight};
    s.n = capNormalLocal(cap);
    s.dpdu = Vec3(-y, x, 0) * kTwoPi;
    s.dpdv = Vec3(cx, cy, 0) * rv;
    s.u = azimuthU(x, y);
    s.v = capV(cap, std::min(rho, capRadius), capRadius);
    return s;
}

Bounds3 frustumBounds(const ShapeFrame& local, float halfHeight, float rBase, float rTop) {
    // The stored solid, in double: axis frame.n through the centre, ends at ±halfHeight.
    const Vec3d a(local.frame.n);
    const Vec3d pBase = local.centre - a * double(halfHeight), pTop = local.centre + a * double(halfHeight);
    const Vec3d e = circleHalfExtent(a);
    return roundOutward(min(pBase - e * double(rBase), pTop - e * double(rTop)),
                        max(pBase + e * double(rBase), pTop + e * double(rTop)), halfHeight + std::max(rBase, rTop));
}

}  // namespace penumbra
