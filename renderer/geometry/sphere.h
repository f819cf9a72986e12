// Sphere: the solid ball of `radius` around `centre`. World units; t in units of |ray.d|.
//
// (u, v) are spherical coordinates about the world +y axis (y is up): u = φ/2π ∈ [0, 1) with
// φ = atan2(x, z) measured from +z toward +x (right-handed about +y); v = θ/π ∈ [0, 1] with θ the
// angle from -y, so v = 0 at the south pole and 1 at the north pole (as a cylinder's v runs base
// to top). cross(dpdu, dpdv) points outward; both vanish or degenerate at the poles.
// The normal points out of the ball; `inside` says the ray came from within.
//
// Numerics: the ray is restated at its closest approach to the centre (LocalRay), which is where
// the perpendicular distance of Haines et al. is measured: disc = a·(r² − |g|²).
#pragma once

#include <string>

#include "geometry/bounds.h"
#include "geometry/quadratic.h"
#include "geometry/ray.h"
#include "geometry/shape_frame.h"
#include "geometry/shape_hit.h"

namespace penumbra {

struct Sphere {
    static constexpr const char* kKind = "spheres";
    ShapeFrame local;  // world axes at the centre
    double radius = 0;

    // Expects validateSphere(centre, radius) to have passed.
    static Sphere make(const Vec3& centre, float radius);
    // The sphere as the scene gave it (16 bytes, against the 104 of a Sphere).
    struct Compact {
        Vec3 centre;
        float radius;
        Sphere expand() const { return make(centre, radius); }
    };

    Bounds3 bounds() const;
    bool intersect(const Ray& ray, ShapeHit& hit) const;
    bool occluded(const Ray& ray) const;
    ShapeSurface surface(const Ray& ray, const ShapeHit& hit) const;

    // Where the local ray is inside the ball.
    Span span(const LocalRay& ray) const;
};

std::string validateSphere(const Vec3& centre, float radius);

}  // namespace penumbra
