// Cylinder: the points within `radius` of the segment base→top, as a closed solid (caps = true)
// or as the open tube of its side alone (caps = false). World units; rays of any direction
// length (t is in units of |ray.d|).
//
// Local frame (axial_solid.h): origin at the axis midpoint, z along base→top, |z| <= halfHeight,
// side x² + y² = r². (u, v) as in axial_solid.h: u = φ/2π about the axis from frame.s;
// side v ∈ [0,1] base to top; base cap v ∈ [-2,-1] (centre -2); top cap v ∈ [2,3] (centre 3).
// Normals point out of the solid on every part; `inside` says the ray came from within.
//
// Numerics: the ray is restated relative to the centre at its point of closest approach
// (LocalRay); the side's discriminant comes from the perpendicular distance of that ray's
// projection from the axis, r² − |g − (g·e/e·e)e|² (Haines et al.), and the roots from the stable
// pair of quadratic.h. Side and caps meet by the rim rule of axial_solid.h.
// Policy for a ray exactly parallel to the axis (HARD_CASES #2, #4, #5): the side equation says
// nothing, so the ray is inside the side surface everywhere if its distance from the axis rounds
// to <= r and nowhere otherwise. A closed cylinder is then hit on a cap (at the rim for a ray on
// the side surface itself) or missed; the side is never reported for such a ray, and a tube
// without caps never hits it.
#pragma once

#include <string>

#include "geometry/axial_solid.h"
#include "geometry/bounds.h"
#include "geometry/ray.h"
#include "geometry/shape_frame.h"
#include "geometry/shape_hit.h"

namespace penumbra {

struct Cylinder {
    static constexpr const char* kKind = "cylinders";
    ShapeFrame local;
    double halfHeight = 0, radius = 0;
    bool caps = true;

    // Expects validateCylinder(base, top, radius) to have passed.
    static Cylinder make(const Vec3& base, const Vec3& top, float radius, bool caps);
    // The cylinder as the scene gave it (32 bytes, against the 120 of a Cylinder).
    struct Compact {
        Vec3 base, top;
        float radius;
        bool caps;
        Cylinder expand() const { return make(base, top, radius, caps); }
    };

    Bounds3 bounds() const { return frustumBounds(local, halfHeight, radius, radius); }
    // Closest hit with ray.tMin < t < ray.tMax; fills `hit` only on a hit.
    bool intersect(const Ray& ray, ShapeHit& hit) const;
    bool occluded(const Ray& ray) const;
    // The full record of a hit `intersect` returned (p and n rebuilt from its u, v).
    ShapeSurface surface(const Ray& ray, const ShapeHit& hit) const;

    // Where the local ray is inside the infinite side surface x² + y² <= r².
    Span sideSpan(const LocalRay& ray) const;
    double errorScale() const { return halfHeight + radius; }
    double boundingRadiusSquared() const { return halfHeight * halfHeight + radius * radius; }
};

std::string validateCylinder(const Vec3& base, const Vec3& top, float radius);

}  // namespace penumbra
