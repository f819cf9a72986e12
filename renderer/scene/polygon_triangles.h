// How a mesh file's polygon becomes triangles, the same for OBJ and PLY so that one mesh in
// either format gives the same triangles. Corners are numbered 0..n−1 in the file's order, and
// every triangle keeps the polygon's winding. A triangle stays as it is; a quad is split along
// its shorter diagonal — the split closer to a non-planar quad's surface; a tie (a square)
// splits along 1–3, as tinyobjloader did, so meshes rendered before keep their images; larger
// polygons (assumed convex and planar) become a fan from corner 0.
#pragma once

#include <cstddef>

#include "math/vec3.h"

namespace penumbra {

// Calls triangle(a, b, c) with corner numbers for each of the polygon's n − 2 triangles (n >= 3);
// positionOf(k) is corner k's position (read for quads only).
template <typename PositionOf, typename Triangle>
void triangulatePolygon(size_t n, PositionOf positionOf, Triangle triangle) {
    if (n == 4) {
        const Vec3 p0 = positionOf(0), p1 = positionOf(1), p2 = positionOf(2), p3 = positionOf(3);
        if (lengthSquared(p2 - p0) < lengthSquared(p3 - p1)) {
            triangle(0, 1, 2);
            triangle(0, 2, 3);
        } else {
            triangle(0, 1, 3);
            triangle(1, 2, 3);
        }
        return;
    }
    for (size_t k = 1; k + 1 < n; ++k) triangle(0, k, k + 1);
}

}  // namespace penumbra
