// Frame: an orthonormal basis (s, t, n) built from one unit vector n without branches on
// near-degenerate input (Duff et al. 2017, "Building an Orthonormal Basis, Revisited").
// toLocal/fromLocal convert directions; the frame is right-handed: cross(s, t) == n.
#pragma once

#include "math/vec3.h"

namespace penumbra {

template <typename T>
struct FrameT {
    Vec3T<T> s, t, n;

    static FrameT fromNormal(const Vec3T<T>& n) {
        const T sign = std::copysign(T(1), n.z);
        const T a = T(-1) / (sign + n.z);
        const T b = n.x * n.y * a;
        return {{T(1) + sign * n.x * n.x * a, sign * b, -sign * n.x}, {b, sign + n.y * n.y * a, -n.y}, n};
    }
    Vec3T<T> toLocal(const Vec3T<T>& v) const { return {dot(v, s), dot(v, t), dot(v, n)}; }
    Vec3T<T> fromLocal(const Vec3T<T>& v) const { return s * v.x + t * v.y + n * v.z; }
};

using Frame = FrameT<float>;

}  // namespace penumbra
