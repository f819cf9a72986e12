// ShapeFrame: the local coordinate system of one analytic shape, and the ray restated in it.
//
// The origin is the shape's centre, held in double: the midpoint of two float points is exact
// in double, so the stored shape sits exactly where the scene put it. (A float midpoint 1e5 from
// the world origin is off by up to 4e-3, which would tilt the normals of a unit cylinder by as
// many radians.) The rotation is a float orthonormal frame; frame.n is the shape's axis
// (cylinder, cone) or normal (disk), the sphere uses the world axes.
//
// LocalRay: the ray with its origin moved along itself to the point closest to the centre and
// its direction normalised, both in double, then rotated and rounded once to float. Moving the
// origin first is what keeps distant rays exact (Haines et al., Ray Tracing Gems ch. 7): every
// local quantity is then of the size of the shape, not of the distance to it. Local t is the
// distance from that point along the unit local direction; world t = (tShift + tLocal) / |d|.
#pragma once

#include "geometry/bounds.h"
#include "geometry/ray.h"
#include "geometry/shape_hit.h"
#include "math/frame.h"
#include "math/vec3.h"

namespace penumbra {

// How many float roundings' worth of the shape's size (errorScale) a reprojected point may be
// off the stored surface *as the intersector sees it*, intersector error included: reprojection
// (≈4), the float frame's departure from orthonormality (≈3), rounding the secondary ray's
// local origin (≈2) and the discriminant of its near-tangent test (≈4). 32 leaves a margin of
// about two, and costs an offset of 2e-6 of the shape's size. See cylinder_test's Reintersect.
constexpr int kShapeLocalErrorTerms = 32;

struct LocalRay {
    Vec3 o;         // point of the ray closest to the shape's centre, local coordinates
    Vec3 d;         // unit direction, local coordinates
    double tShift;  // distance along the ray from ray.o to o (world units)
    double length;  // |ray.d|

    float worldT(float tLocal) const { return float((tShift + double(tLocal)) / length); }
    float localT(float tWorld) const { return float(double(tWorld) * length - tShift); }
    Vec3 at(float tLocal) const { return o + d * tLocal; }
};

// A point of a shape's surface with its outward normal, tangents and parameters, in local
// coordinates; ShapeFrame::toWorld turns it into the caller's ShapeSurface.
struct LocalSurface {
    Vec3 p, n, dpdu, dpdv;
    float u, v;
};

struct ShapeFrame {
    Vec3d centre;
    Frame frame;

    // `axis`: any non-zero length; frame.n = axis / |axis|.
    static ShapeFrame make(const Vec3d& centre, const Vec3d& axis);
    static ShapeFrame worldAxes(const Vec3d& centre);

    // False, with `out` untouched, for a ray no shape can hit: a non-finite origin or direction,
    // a direction whose components are all zero or denormal, or an origin too far away for float.
    bool toLocal(const Ray& ray, LocalRay& out) const;

    Vec3d pointToWorldExact(const Vec3d& pLocal) const;
    Vec3 pointToWorld(const Vec3& pLocal) const { return Vec3(pointToWorldExact(Vec3d(pLocal))); }
    Vec3 vectorToWorld(const Vec3& vLocal) const { return frame.fromLocal(vLocal); }

    // `errorScale`: the shape's size (largest local coordinate of its surface), which sets the
    // local part of pError; `rayDirection` decides `inside`.
    ShapeSurface toWorld(const LocalSurface& s, float errorScale, const Vec3& rayDirection) const;
};

// u = φ/2π ∈ [0, 1) for the azimuth φ = atan2(y, x) of the direction (x, y).
float azimuthU(float x, float y);

// The unit vector (cx, cy) along (x, y); (1, 0) at the origin, where every direction is as good.
void radialUnit(float x, float y, float& cx, float& cy);

// Half-extent along each world axis of a unit circle perpendicular to the unit vector n:
// sqrt(1 - n_i²), computed without cancelling.
Vec3d circleHalfExtent(const Vec3d& n);

// The float box around [lo, hi] (double, the stored shape's exact box) that also holds every
// point the shape's surface() can return: grown by its pError and rounded outward.
Bounds3 roundOutward(const Vec3d& lo, const Vec3d& hi, float errorScale);

}  // namespace penumbra
