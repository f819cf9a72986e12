#include "lights/spherical_rectangle.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

bool SphericalRectangle::init(const Vec3d& o, const Vec3d& s, const Vec3d& ex, const Vec3d& ey) {
    o_ = o;
    const double exLength = length(ex), eyLength = length(ey);
    x_ = ex / exLength;
    y_ = ey / eyLength;
    z_ = cross(x_, y_);
    const Vec3d d = s - o;
    x0_ = dot(d, x_);
    y0_ = dot(d, y_);
    z0_ = dot(d, z_);
    if (z0_ > 0) {  // work in the frame where the rectangle lies at negative z
        z0_ = -z0_;
        z_ = -z_;
    }
    if (!(z0_ < 0)) return false;
    x1_ = x0_ + exLength;
    y1_ = y0_ + eyLength;
    const Vec3d v00(x0_, y0_, z0_), v01(x0_, y1_, z0_), v10(x1_, y0_, z0_), v11(x1_, y1_, z0_);
    const Vec3d n0 = normalize(cross(v00, v10)), n1 = normalize(cross(v10, v11));
    const Vec3d n2 = normalize(cross(v11, v01)), n3 = normalize(cross(v01, v00));
    const double g0 = std::acos(std::clamp(-dot(n0, n1), -1.0, 1.0));
    const double g1 = std::acos(std::clamp(-dot(n1, n2), -1.0, 1.0));
    const double g2 = std::acos(std::clamp(-dot(n2, n3), -1.0, 1.0));
    const double g3 = std::acos(std::clamp(-dot(n3, n0), -1.0, 1.0));
    b0_ = n0.z;
    b1_ = n2.z;
    k_ = 2 * M_PI - g2 - g3;
    solidAngle_ = g0 + g1 - k_;
    // Below this the angle sums cancel to a few digits; area sampling is as good there.
    return solidAngle_ > 1e-9 && std::isfinite(solidAngle_);
}

Vec3d SphericalRectangle::sample(double u, double v) const {
    // The x coordinate from the first dimension, by inverting the area of the partial
    // spherical rectangle [x0, xu] (Ureña et al. eq. 5–8).
    const double au = u * solidAngle_ + k_;
    const double fu = (std::cos(au) * b0_ - b1_) / std::sin(au);
    double cu = std::copysign(1.0, fu) / std::sqrt(fu * fu + b0_ * b0_);
    cu = std::clamp(cu, -1.0, 1.0);
    double xu = -(cu * z0_) / std::sqrt(std::max(1e-300, 1 - cu * cu));
    xu = std::clamp(xu, x0_, x1_);
    // Then y uniformly in the cosine-weighted height along that line (eq. 10–11).
    const double dist = std::sqrt(xu * xu + z0_ * z0_);
    const double h0 = y0_ / std::sqrt(dist * dist + y0_ * y0_);
    const double h1 = y1_ / std::sqrt(dist * dist + y1_ * y1_);
    const double hv = h0 + v * (h1 - h0), hv2 = hv * hv;
    const double yv = hv2 < 1 - 1e-12 ? hv * dist / std::sqrt(1 - hv2) : y1_;
    return o_ + x_ * xu + y_ * std::clamp(yv, y0_, y1_) + z_ * z0_;
}

}  // namespace penumbra
