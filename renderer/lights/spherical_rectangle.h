// Uniform sampling of the solid angle a rectangle subtends from a point (Ureña, Fajardo, King
// 2013, "An Area-Preserving Parametrization for Spherical Rectangles"). A map from the unit
// square to the rectangle whose Jacobian is constant in solid angle: stratified (u, v) give
// stratified directions, and every sample has pdf 1/Ω with Ω the exact solid angle. The
// rectangle is corner s and perpendicular edges ex, ey. Computed in double: in float the
// construction loses all digits for rectangles that subtend less than ~1e-6 sr.
#pragma once

#include "math/vec3.h"

namespace penumbra {

class SphericalRectangle {
  public:
    // Returns false (and the object is unusable) when o lies in the rectangle's plane or the
    // solid angle is too small to sample this way; callers then sample by area.
    bool init(const Vec3d& o, const Vec3d& s, const Vec3d& ex, const Vec3d& ey);

    double solidAngle() const { return solidAngle_; }
    // The point on the rectangle for (u, v) ∈ [0,1)².
    Vec3d sample(double u, double v) const;

  private:
    Vec3d o_, x_, y_, z_;
    double x0_, y0_, z0_, x1_, y1_;
    double b0_, b1_, k_;
    double solidAngle_ = 0;
};

}  // namespace penumbra
