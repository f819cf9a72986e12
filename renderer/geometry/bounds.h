// Bounds3: an axis-aligned box [lo, hi] in world units. An empty box has lo > hi on every
// axis (lo = +inf, hi = -inf), so uniting with it is a no-op and it contains nothing.
// Boxes of analytic shapes are built conservatively: every point the shape's intersector
// can report lies inside.
#pragma once

#include <limits>

#include "math/vec3.h"

namespace penumbra {

struct Bounds3 {
    Vec3 lo{std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
            std::numeric_limits<float>::infinity()};
    Vec3 hi{-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
            -std::numeric_limits<float>::infinity()};

    static Bounds3 empty() { return {}; }
    static Bounds3 of(const Vec3& a, const Vec3& b) { return {min(a, b), max(a, b)}; }

    bool isEmpty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
    bool contains(const Vec3& p) const {
        return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
    }
    bool contains(const Bounds3& b) const { return b.isEmpty() || (contains(b.lo) && contains(b.hi)); }
    Vec3 extent() const { return isEmpty() ? Vec3{} : hi - lo; }
    Vec3 centre() const { return (lo + hi) * 0.5f; }
    Bounds3& expand(const Vec3& p) {
        lo = min(lo, p);
        hi = max(hi, p);
        return *this;
    }
};

inline Bounds3 unite(const Bounds3& a, const Bounds3& b) { return {min(a.lo, b.lo), max(a.hi, b.hi)}; }
inline Bounds3 unite(const Bounds3& a, const Vec3& p) { return {min(a.lo, p), max(a.hi, p)}; }

}  // namespace penumbra
