// Tessellation of the analytic shapes into triangle meshes, from the same parameters as their
// make() functions (cylinder.h, cone.h, sphere.h, disk.h): a reference for render and
// performance comparisons with Embree's native triangles. World units.
//
// Conventions: every vertex lies on the true surface (an inscribed polyhedron; the float
// rounding of a vertex is the only departure), so the mesh lies inside the convex solid.
// Triangles wind counter-clockwise seen from outside, so cross(p1 - p0, p2 - p0) points out of
// the solid (for a disk: along its normal). Vertices are shared by index between the side and
// the caps, so a capped cylinder / cone and a sphere are closed: every edge is used by exactly two
// triangles, once in each direction. The azimuth starts where the shape's own u = 0 does.
//
// `triangles` is a budget: the result has the nearest count the shape's layout allows (never
// fewer than 3 segments); 32, 128, 512, 2048 … come out exact for every shape. A cylinder or cone
// side needs no rings along the axis (a ruled surface: the chords between the two rims lie on it
// exactly), so the whole budget goes around the axis: 4 triangles per segment for a capped frustum
// (2 side, 1 per cap), 2 for a capped pointed cone or an open tube.
//
// maxError is the tessellation's largest distance from the true surface measured radially, in
// the cross-section perpendicular to the axis (cylinder, cone, disk) or from the centre (sphere):
// the chord error r·(1 − cos(π/k)) of a circle of radius r in k segments at the widest rim. It is
// what moves a silhouette seen side-on and bounds the Euclidean distance to the surface above.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "math/vec3.h"

namespace penumbra {

struct Tessellation {
    std::vector<Vec3> positions;
    std::vector<uint32_t> indices;  // three per triangle, outward winding
    int segments = 0;               // around the axis (cylinder, cone, disk) or in longitude (sphere)
    int bands = 0;                  // sphere only: latitude bands pole to pole
    double maxError = 0;            // scene units, as above

    size_t triangleCount() const { return indices.size() / 3; }
};

Tessellation tessellateCylinder(const Vec3& base, const Vec3& top, float radius, bool caps, int triangles);
// Either radius may be 0 (a pointed end is one apex vertex, with no cap), as in Cone::make.
Tessellation tessellateCone(const Vec3& base, const Vec3& top, float baseRadius, float topRadius, bool caps,
                            int triangles);
// A UV grid with poles on the world y axis (as Sphere's v), polar bands as triangle fans; of the
// grids closest to the budget, the one with the smallest maxError.
Tessellation tessellateSphere(const Vec3& centre, float radius, int triangles);
// A fan around the centre; `normal` need not be unit.
Tessellation tessellateDisk(const Vec3& centre, const Vec3& normal, float radius, int triangles);

// The chord error r·(1 − cos(π/k)) of a regular k-gon inscribed in a circle of radius r.
double circleChordError(double radius, int segments);
// The largest distance from the sphere of the UV grid with `segments` in longitude and `bands`
// in latitude: r minus the smallest distance from the centre to any of its (planar) faces.
double sphereGridError(double radius, int segments, int bands);

}  // namespace penumbra
