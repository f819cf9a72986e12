// Parallelogram: corner c and edges eu, ev; points c + u·eu + v·ev for u, v in [0,1].
// Its normal is normalize(eu × ev) — the side a quad light emits to. Used for quad objects
// and quad lights; Embree's quad primitive (v0 = c, v1 = c+eu, v2 = c+eu+ev, v3 = c+ev)
// returns exactly this (u, v) parameterisation.
#pragma once

#include <algorithm>
#include <cmath>

#include "math/float_error.h"
#include "math/vec3.h"

namespace penumbra {

struct Parallelogram {
    Vec3 corner, edgeU, edgeV;

    Vec3 point(float u, float v) const { return corner + edgeU * u + edgeV * v; }
    Vec3 normal() const {
        const Vec3 n = cross(edgeU, edgeV);
        return std::isfinite(length(n)) ? n / length(n) : Vec3(normalize(Vec3d(n)));
    }
    // In float, unless |eu × ev|² overflows it (edges of about 1e9 and longer): then in double,
    // so that a quad 1e17 wide has its area (1e34) and normal, not inf and 0.
    float area() const {
        const Vec3 n = cross(edgeU, edgeV);
        return std::isfinite(length(n)) ? length(n) : float(length(Vec3d(n)));
    }
    // Absolute error bound of point(u, v), per axis: (corner + edgeU·u) + edgeV·v rounds four
    // times, so γ(2)·|p| for the two sums and γ(3)·(|edgeU·u| + |edgeV·v|) for the terms — the
    // quad's own coordinates. Embree's quad (vertex(i), rounded) may lie off the parallelogram by
    // its vertices' rounding; only rays leaving the quad could see that, and the tracer drops
    // their hits on it (accel/accel.h).
    Vec3 pointError(float u, float v) const {
        return abs(point(u, v)) * gamma(2) + (abs(edgeU * u) + abs(edgeV * v)) * gamma(3);
    }
    // Vertices in Embree's quad order.
    Vec3 vertex(int i) const {
        switch (i) {
            case 0: return corner;
            case 1: return corner + edgeU;
            case 2: return corner + edgeU + edgeV;
            default: return corner + edgeV;
        }
    }
};

}  // namespace penumbra
