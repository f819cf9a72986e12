// Irradiance at point p with unit normal n from a planar polygon of constant radiance L, by
// Lambert's formula E = (L/2)·|Σᵢ θᵢ (n·Γᵢ)|, θᵢ = acos(uᵢ·uᵢ₊₁), Γᵢ = normalize(uᵢ × uᵢ₊₁),
// uᵢ the unit vectors from p to the vertices. The polygon is first clipped to the half-space
// above p's tangent plane. Computed in double; visibility is not considered.
// Returns E / L, the polygon's projected solid angle (sr), so E = L · result.
#pragma once

#include <vector>

#include "math/vec3.h"

namespace penumbra {

double polygonProjectedSolidAngle(const Vec3d& p, const Vec3d& n, const std::vector<Vec3d>& vertices);

}  // namespace penumbra
