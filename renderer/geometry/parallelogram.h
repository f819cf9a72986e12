// Parallelogram: corner c and edges eu, ev; points c + u·eu + v·ev for u, v in [0,1].
// Its normal is normalize(eu × ev) — the side a quad light emits to. Used for quad objects
// and quad lights; Embree's quad primitive (v0 = c, v1 = c+eu, v2 = c+eu+ev, v3 = c+ev)
// returns exactly this (u, v) parameterisation.
#pragma once

#include "math/float_error.h"
#include "math/vec3.h"

namespace penumbra {

struct Parallelogram {
    Vec3 corner, edgeU, edgeV;

    Vec3 point(float u, float v) const { return corner + edgeU * u + edgeV * v; }
    Vec3 normal() const { return normalize(cross(edgeU, edgeV)); }
    float area() const { return length(cross(edgeU, edgeV)); }
    // Absolute error of point(u, v): three products and two sums per axis, u, v ∈ [0,1].
    Vec3 pointError(float u, float v) const {
        return (abs(corner) + abs(edgeU * u) + abs(edgeV * v)) * gamma(3);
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
