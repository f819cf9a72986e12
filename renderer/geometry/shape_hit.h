// The two records of an analytic-shape hit (two-phase intersection, as in pbrt):
//  - ShapeHit is what an intersect callback returns, cheap and called many times: the ray
//    parameter t (in units of |ray.d|), the OUTWARD geometric normal ng in world space (unit up
//    to rounding) and the surface parameters (u, v) whose meaning each shape documents.
//    (u, v) also tell surface() which part of a composite shape was hit (side or cap), so the
//    adapter must hand them back bit for bit.
//  - ShapeSurface is the full record, built once for the closest hit from the ray and its
//    ShapeHit. All vectors are world space.
#pragma once

#include "math/vec3.h"

namespace penumbra {

struct ShapeHit {
    float t;
    Vec3 ng;
    float u, v;
};

struct ShapeSurface {
    Vec3 p;           // hit point reprojected onto the surface
    Vec3 pError;      // conservative per-axis bound on |p - surface|, for offsetRayOrigin(p, pError, n, w)
    Vec3 n;           // unit OUTWARD geometric normal (analytic gradient); finite everywhere, apex included
    Vec3 dpdu, dpdv;  // ∂p/∂u, ∂p/∂v; cross(dpdu, dpdv) points along +n wherever it is not zero
    float u, v;       // the shape's parametric coordinates (see each shape's header)
    bool inside;      // the ray came from inside the solid: dot(ray.d, n) > 0 (always false for a disk)
};

}  // namespace penumbra
