// Irradiance at point p with unit normal n from a planar polygon of constant radiance L, by
// Lambert's formula E = (L/2)·|Σᵢ θᵢ (n·Γᵢ)|, θᵢ = acos(uᵢ·uᵢ₊₁), Γᵢ = normalize(uᵢ × uᵢ₊₁),
// uᵢ the unit vectors from p to the vertices. The polygon is first clipped to the half-space
// above p's tangent plane. Computed in double; visibility is not considered.
// Returns E / L, the polygon's projected solid angle (sr), so E = L · result.
#pragma once

#include <vector>

#include "math/vec3.h"

namespace penumbra {

// At most kMaxPolygonVertices vertices (clipping adds at most one); no allocation, so the
// integrator can call it per shading point.
constexpr int kMaxPolygonVertices = 15;
double polygonProjectedSolidAngle(const Vec3d& p, const Vec3d& n, const Vec3d* vertices, int count);

inline double polygonProjectedSolidAngle(const Vec3d& p, const Vec3d& n, const std::vector<Vec3d>& vertices) {
    return polygonProjectedSolidAngle(p, n, vertices.data(), int(vertices.size()));
}

}  // namespace penumbra
