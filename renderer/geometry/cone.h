// Cone: the frustum with radius baseRadius at `base` and topRadius at `top`, radius linear in
// between, as a closed solid (caps = true) or its side alone (caps = false). Either radius may be
// 0 (a pointed cone; its "cap" there is the apex point), equal radii give a cylinder. World units;
// t in units of |ray.d|.
//
// Local frame and (u, v) as in axial_solid.h: origin at the axis midpoint, z along base→top,
// |z| <= halfHeight; signed radius h(z) = rMid + slope·z (slope = dr/dz); side x² + y² = h(z)².
// u = φ/2π about the axis from frame.s; side v ∈ [0,1] base to top; base cap v ∈ [-2,-1];
// top cap v ∈ [2,3]. The outward side normal is (cos φ, sin φ, -slope)/sqrt(1 + slope²), finite at
// the apex too (any φ is right there; the ray's own φ is used). `inside`: the ray came from within.
//
// Numerics: no apex anywhere in the formulation, so a cone with r1 = r0(1 + 1e-7) is solved
// exactly as the cylinder is (HARD_CASES #17). The ray is restated at its closest approach to the
// centre (LocalRay); the discriminant is the quadric's value at the vertex of the ray's parabola,
// −a·Q(t_mid) (Haines' perpendicular distance, generalised to the cone), unless the ray is so
// nearly parallel to a generator that the vertex is far off; then b² − ac, whose cancellation is
// the smaller one there. The infinite double cone is cut to the frustum's nappe: a ray steeper than
// the side crosses both nappes, and only the half where h(z) grows along the ray is kept
// (HARD_CASES #16). Side and caps meet by the rim rule of axial_solid.h. A ray along a generator
// line of the side (a == b == 0) is inside everywhere or nowhere, like the cylinder's parallel rays.
#pragma once

#include <cmath>
#include <string>

#include "geometry/axial_solid.h"
#include "geometry/bounds.h"
#include "geometry/ray.h"
#include "geometry/shape_frame.h"
#include "geometry/shape_hit.h"

namespace penumbra {

struct Cone {
    static constexpr const char* kKind = "cones";
    ShapeFrame local;
    double halfHeight = 0;
    double baseRadius = 0, topRadius = 0;
    double rMid = 0;                    // signed radius at z = 0
    double slope = 0;                   // dr/dz
    double cosSlope = 1, sinSlope = 0;  // 1/sqrt(1 + slope²), slope/sqrt(1 + slope²)
    bool caps = true;

    // Expects validateCone(base, top, baseRadius, topRadius) to have passed.
    static Cone make(const Vec3& base, const Vec3& top, float baseRadius, float topRadius, bool caps);
    // The cone as the scene gave it (36 bytes, against the 160 of a Cone).
    struct Compact {
        Vec3 base, top;
        float baseRadius, topRadius;
        bool caps;
        Cone expand() const { return make(base, top, baseRadius, topRadius, caps); }
    };

    Bounds3 bounds() const { return frustumBounds(local, halfHeight, baseRadius, topRadius); }
    bool intersect(const Ray& ray, ShapeHit& hit) const;
    bool occluded(const Ray& ray) const;
    ShapeSurface surface(const Ray& ray, const ShapeHit& hit) const;  // p and n rebuilt from u, v

    // Where the local ray is inside the frustum's nappe of x² + y² <= h(z)².
    Span sideSpan(const LocalRay& ray) const;
    double capRadius(AxialPart cap) const { return cap == AxialPart::TopCap ? topRadius : baseRadius; }
    double errorScale() const { return halfHeight + std::fmax(baseRadius, topRadius); }
    double boundingRadiusSquared() const {
        const double r = std::fmax(baseRadius, topRadius);
        return halfHeight * halfHeight + r * r;
    }
};

// top_radius 0 or base_radius 0 (pointed) and equal radii (a cylinder) are valid; both 0 is not.
std::string validateCone(const Vec3& base, const Vec3& top, float baseRadius, float topRadius);

}  // namespace penumbra
