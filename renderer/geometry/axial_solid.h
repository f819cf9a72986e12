// Pieces shared by the solids of revolution with caps: the cylinder and the cone frustum.
//
// Local frame (ShapeFrame): origin at the midpoint of the axis, z from base to top, so the
// solid lies in the slab |z| <= halfHeight; the base cap is at z = -halfHeight, the top cap at
// z = +halfHeight, and the side is a surface of revolution between them.
//
// Rim rule (watertightness, HARD_CASES #19). A closed solid is the intersection of two convex
// sets, "inside the side surface" and "inside the slab". Along a ray each is one span of t; the
// ray is inside the solid on their intersection, it enters at the larger of the two entries and
// leaves at the smaller of the two exits, and whichever span supplied that end names the surface
// hit (the cap wins a tie). No separate "is the side hit below the cap?" and "is the cap hit
// inside the radius?" tests exist that could disagree at the rim, so no ray can pass between side
// and cap: every ray whose computed spans overlap hits exactly once on the way in and once on the
// way out. An open tube (no caps) keeps the ends of the side span that fall inside the slab.
//
// (u, v) of every part (u around the axis, v along the meridian, base to top):
//   u = φ / 2π ∈ [0, 1), φ the azimuth about the axis from frame.s toward frame.t (right-handed).
//   side      v ∈ [0, 1] : z = -halfHeight + 2·halfHeight·v
//   base cap  v ∈ [-2, -1]: v = ρ / r_base - 2 (-2 at the centre, -1 at the rim)
//   top cap   v ∈ [2, 3]  : v = 3 - ρ / r_top  (2 at the rim, 3 at the centre)
// ρ is the distance from the axis. The gaps between the ranges make the part readable from v
// alone (partFromV), which is how surface() knows what intersect() hit. With this orientation
// cross(dpdu, dpdv) points outward on every part.
#pragma once

#include <cstdint>

#include "geometry/bounds.h"
#include "geometry/quadratic.h"
#include "geometry/shape_frame.h"

namespace penumbra {

enum class AxialPart : uint8_t { Side, BaseCap, TopCap };

struct AxialCrossing {
    double tLocal;  // local ray parameter (LocalRay)
    float t;        // world ray parameter
    AxialPart part;
};

// Where the local ray is inside the slab |z| <= halfHeight, and through which cap it enters
// and leaves. A ray perpendicular to the axis is inside everywhere or nowhere.
struct SlabSpan {
    Span span;
    AxialPart enterCap, exitCap;
};
SlabSpan slabSpan(const LocalRay& ray, double halfHeight);

// The closest crossing of the boundary with tMin < t < tMax (world t), by the rim rule above;
// `side` is the span where the ray is inside the infinite side surface. False when none.
bool firstCrossing(const LocalRay& ray, const Span& side, const SlabSpan& slab, bool caps, float tMin, float tMax,
                   AxialCrossing& out);

inline AxialPart partFromV(float v) {
    return v < -0.5f ? AxialPart::BaseCap : (v > 1.5f ? AxialPart::TopCap : AxialPart::Side);
}
float sideV(double z, double halfHeight);
inline double sideZ(float v, double halfHeight) { return (2 * double(v) - 1) * halfHeight; }
float capV(AxialPart cap, double rho, double capRadius);
inline Vec3d capNormalLocal(AxialPart cap) { return {0, 0, cap == AxialPart::TopCap ? 1.0 : -1.0}; }

// Outward unit normal of a side with slope dr/dz at azimuth (cx, cy) (a unit vector):
// (cx, cy, -slope)/sqrt(1 + slope²) = (cx·cosSlope, cy·cosSlope, -sinSlope).
inline Vec3d sideNormalLocal(double cx, double cy, double cosSlope, double sinSlope) {
    return {cx * cosSlope, cy * cosSlope, -sinSlope};
}
// The same at the side point (x, y, ·); at the axis (a cone's apex), where any azimuth is as good
// as another, (1, 0) keeps it finite.
Vec3d sideNormalAt(double x, double y, double cosSlope, double sinSlope);

// The z of the side point p (local) kept edgeMargin away from the caps, whose outward normals are
// (0, 0, ±1), so that a refracted ray entering just below a rim starts inside the slab.
double sideZInside(const ShapeFrame& local, double errorScale, const Vec3d& p, const Vec3d& nSide, double halfHeight);

// The ShapeHit of a crossing: the outward normal in world space and (u, v), from the local
// point of the crossing and, for the side, its outward local normal.
ShapeHit axialHit(const ShapeFrame& local, const AxialCrossing& x, const Vec3d& p, const Vec3d& sideNormal,
                  double halfHeight, double capRadius);

// The surface record of the cap point with parameters (u, v), kept edgeMargin away from the side
// (whose outward normal at the rim is sideNormal(cx, cy) = (cx·cosSlope, cy·cosSlope, -sinSlope)).
LocalSurface capSurfaceLocal(const ShapeFrame& local, double errorScale, float u, float v, AxialPart cap,
                             double halfHeight, double capRadius, double cosSlope, double sinSlope);

// Tight conservative box of the frustum with radius rBase at z = -halfHeight and rTop at
// +halfHeight (equal radii: a cylinder), grown by the same error bound as pError.
Bounds3 frustumBounds(const ShapeFrame& local, double halfHeight, double rBase, double rTop);

}  // namespace penumbra
