// Closed-form integrals of cosine-power lobes over a planar polygon of constant radiance seen
// from a point p, for the ratio estimator's unshadowed light. Directions ω are unit vectors
// from p; the polygon is first clipped to the half-spaces where the integrand's cosines are
// positive, so the clamped lobes integrate exactly. Computed in double; visibility is not
// considered; the winding of the vertices does not matter.
//  - polygonProjectedSolidAngle: ∫ max(0, n·ω) dω (sr), Lambert's formula
//    (L/2)·|Σᵢ θᵢ (n·Γᵢ)|, θᵢ the angle of edge i seen from p, Γᵢ its unit plane normal; the
//    irradiance from radiance L is L times it.
//  - polygonPhongMoment: ∫ max(0, r·ω)ᵉ · max(0, n·ω) dω (sr) for an integer e ≥ 0, Arvo's
//    double-axis moment ("Applications of irradiance tensors to the simulation of
//    non-Lambertian phenomena", SIGGRAPH 1995) — the Phong lobe around the mirror direction r
//    times the receiver's cosine. O(e) per edge by Arvo's recurrences (derivation in the .cpp).
#pragma once

#include <vector>

#include "math/vec3.h"

namespace penumbra {

// At most kMaxPolygonVertices vertices; no allocation, so the integrator can call these per
// shading point.
constexpr int kMaxPolygonVertices = 15;
double polygonProjectedSolidAngle(const Vec3d& p, const Vec3d& n, const Vec3d* vertices, int count);
double polygonPhongMoment(const Vec3d& p, const Vec3d& n, const Vec3d& r, int exponent, const Vec3d* vertices,
                          int count);

inline double polygonProjectedSolidAngle(const Vec3d& p, const Vec3d& n, const std::vector<Vec3d>& vertices) {
    return polygonProjectedSolidAngle(p, n, vertices.data(), int(vertices.size()));
}
inline double polygonPhongMoment(const Vec3d& p, const Vec3d& n, const Vec3d& r, int exponent,
                                 const std::vector<Vec3d>& vertices) {
    return polygonPhongMoment(p, n, r, exponent, vertices.data(), int(vertices.size()));
}

}  // namespace penumbra
