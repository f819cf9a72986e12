// Placement: where one instance puts its prototype — worldFromObject x ↦ M·x + t, given by the
// scene as twelve floats (the rows of M | t), which define it exactly — and the float inverse of
// M. Rays go into object space and hits come back in double precision, so the only errors are
// the final roundings and the inverse's own rounding; pointToWorld's bound covers them, so a ray
// spawned from the world point and sent back into object space still starts on the correct
// side of the surface. The identity is exact both ways: an identity-placed instance gives
// bit-for-bit the hits of its prototype placed directly.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "geometry/bounds.h"
#include "geometry/ray.h"
#include "math/matrix3.h"
#include "math/vec3.h"

namespace penumbra {

class Placement {
  public:
    // The largest ‖M‖·‖M⁻¹‖ (row-sum norms) accepted: beyond it float rays lose too much in the
    // round trip into object space.
    static constexpr double kMaxCondition = 1e6;

    // From the rows of (M | t), or the reason they do not place anything (M singular or too
    // close to it, an inverse beyond float range).
    static std::optional<Placement> fromRows(const std::array<float, 12>& rows, std::string& problem);

    Ray objectRay(const Ray& world) const;
    // The world point of object-space point p (with error bound pError), and its error bound.
    void pointToWorld(Vec3 p, Vec3 pError, Vec3& pWorld, Vec3& pErrorWorld) const;  // outputs may alias inputs
    Vec3 vectorToWorld(const Vec3& v) const;
    // Unit world normal of object-space normal n (by M's inverse transpose).
    Vec3 normalToWorld(const Vec3& n) const;
    // The linear part of objectFromWorld (M⁻¹, rounded).
    Matrix3 objectFromWorld() const;
    // A box containing the image of `box` (empty stays empty).
    Bounds3 boundsToWorld(const Bounds3& box) const;
    bool isIdentity() const;
    const std::array<float, 12>& rows() const { return m_; }

  private:
    Vec3d apply(const Vec3d& x) const;  // M·x (no t)

    std::array<float, 12> m_;    // (M | t), row-major
    std::array<float, 9> mInv_;  // M⁻¹, row-major, each entry the float nearest the exact inverse's
};

}  // namespace penumbra
