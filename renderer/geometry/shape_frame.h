// ShapeFrame: the local coordinate system of one analytic shape, and the ray restated in it.
//
// Local arithmetic is double; only the interface (rays, ShapeHit, ShapeSurface) is float. The
// origin is the shape's centre: the midpoint of two float points is exact in double, so the
// stored shape sits exactly where the scene put it (a float midpoint 1e5 from the world origin is
// off by up to 4e-3, which would tilt a unit cylinder's normals by as many radians). The frame
// is orthonormal in double (Duff et al.): a float frame tilts the axis by up to 6e-8 rad, which
// for a needle of radius 1e-4 and length 1 turns normals by 3e-4 rad at its ends. frame.n is the
// shape's axis (cylinder, cone) or normal (disk); the sphere uses the world axes.
//
// LocalRay: the ray with its origin moved along itself to the point closest to the centre and its
// direction normalised (Haines et al., Ray Tracing Gems ch. 7). Moving the origin first keeps
// every local quantity the size of the shape rather than of its distance, which is what makes
// distant and grazing rays exact: a float textbook quadratic 1e4 away wrongly hits a unit cylinder
// at distance 2 from its axis, and double only moves that failure further out. Local t is the
// distance from that point along the unit local direction; world t = (tShift + tLocal) / |d|.
#pragma once

#include "geometry/bounds.h"
#include "geometry/ray.h"
#include "geometry/shape_hit.h"
#include "math/frame.h"
#include "math/vec3.h"

namespace penumbra {

// pError beyond the float rounding of p itself (gamma(1)·|p|), as a fraction of the shape's size
// (errorScale): the double arithmetic that rebuilds p and that intersects a secondary ray from
// it errs by ~1e-16 of the size, near-tangent discriminants included. 1e-12 covers that with room
// to spare and still keeps p off the surface where its float rounding is zero (p = 0 exactly).
constexpr double kShapeLocalError = 1e-12;

struct LocalRay {
    Vec3d o;        // point of the ray closest to the shape's centre, local coordinates
    Vec3d d;        // unit direction, local coordinates
    double tShift;  // distance along the ray from ray.o to o (world units)
    double length;  // |ray.d|

    float worldT(double tLocal) const { return float((tShift + tLocal) / length); }
    Vec3d at(double tLocal) const { return o + d * tLocal; }
};

// A point of a shape's surface with its outward normal, tangents and parameters, in local
// coordinates; ShapeFrame::toWorld turns it into the caller's ShapeSurface. Shapes build it from
// the hit's (u, v), not from o + t·d: 1e4 away the float t alone pins the point down only to
// ulp(1e4) along the ray, which would tilt a unit cylinder's normal by 1e-3 (cf. triangle.h),
// while (u, v) carry 24 bits of position on the surface itself.
struct LocalSurface {
    Vec3d p, n, dpdu, dpdv;
    float u, v;
};

struct ShapeFrame {
    Vec3d centre;
    FrameT<double> frame;

    // `axis`: any non-zero length; frame.n = axis / |axis|.
    static ShapeFrame make(const Vec3d& centre, const Vec3d& axis);
    static ShapeFrame worldAxes(const Vec3d& centre);

    // False, with `out` untouched, for a ray no shape can hit: a non-finite origin or direction,
    // or a direction whose components are all zero or denormal; and for one that passes farther
    // than sqrt(radiusSquared) from the centre, since nothing of a shape inside that sphere can be
    // hit (the cheap early out for rays the box let by, most shadow rays near a shape: decided
    // before the rotation into the frame, which distances do not depend on).
    bool toLocal(const Ray& ray, double radiusSquared, LocalRay& out) const;

    Vec3d pointToWorld(const Vec3d& pLocal) const { return centre + frame.fromLocal(pLocal); }
    Vec3 vectorToWorld(const Vec3d& vLocal) const { return Vec3(frame.fromLocal(vLocal)); }

    // Per-axis bound on the float rounding of a world point of this shape and on the local error
    // of its reconstruction, for a shape whose surface lies within errorScale of the centre.
    static Vec3 pointError(const Vec3& p, double errorScale);
    // How far a rebuilt point near an edge (a rim) must stay from it, measured along the outward
    // normal m of the *other* face there, so that rounded to float and offset by offsetRayOrigin
    // into the solid it still lies inside that face too: a refracted ray entering next to a rim
    // must start inside. Rounding p moves it by at most gamma(1)·|p| per axis, offsetRayOrigin's
    // sum and step away by up to 3 times that, and its offset along the face normal n by pError
    // has a component n·m along m. pWorld: the point (roughly), m and n: local unit normals.
    double edgeMargin(const Vec3& pWorld, double errorScale, const Vec3d& m, const Vec3d& n) const;

    // `errorScale`: the shape's size (largest distance of its surface from the centre), which
    // sets pError; `rayDirection` decides `inside`.
    ShapeSurface toWorld(const LocalSurface& s, double errorScale, const Vec3& rayDirection) const;
};

// u = φ/2π ∈ [0, 1) for the azimuth φ = atan2(y, x) of the direction (x, y).
float azimuthU(double x, double y);

// The unit vector (cos 2πu, sin 2πu), exact at quarter turns.
void circleFromU(float u, double& cx, double& cy);

// Half-extent along each world axis of a unit circle perpendicular to the unit vector n:
// sqrt(1 - n_i²), computed without cancelling.
Vec3d circleHalfExtent(const Vec3d& n);

// The float box around [lo, hi] (double, the stored shape's exact box) that also holds every
// point the shape's surface() can return: grown by its pError and rounded outward.
Bounds3 roundOutward(const Vec3d& lo, const Vec3d& hi, double errorScale);

}  // namespace penumbra
