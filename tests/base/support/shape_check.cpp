#include "support/shape_check.h"

#include <cstdio>

namespace penumbra::test {

double ulpAt(double x) {
    x = std::fabs(x);
    if (!(x >= FLT_MIN)) return std::ldexp(1.0, -149);
    return std::ldexp(1.0, std::ilogb(x) - 23);
}

long double angleBetween(const Vec3T<long double>& a, const Vec3T<long double>& b) {
    const Vec3T<long double> c = cross(a, b);
    return std::atan2(std::sqrt(dot(c, c)), dot(a, b));
}

Vec3 Placement::point(const Vec3d& p) const {
    Vec3d q = shift;
    for (int i = 0; i < 3; ++i) q[i] += rot[i][0] * p.x + rot[i][1] * p.y + rot[i][2] * p.z;
    return Vec3(q);
}

Vec3 Placement::vector(const Vec3d& v) const {
    Vec3d q;
    for (int i = 0; i < 3; ++i) q[i] = rot[i][0] * v.x + rot[i][1] * v.y + rot[i][2] * v.z;
    return Vec3(q);
}

Placement makePlacement(const std::string& name, const Vec3d& axis, double angle, const Vec3d& shift) {
    // Rodrigues' rotation about `axis` by `angle`.
    const Vec3d k = normalize(axis);
    const double c = std::cos(angle), s = std::sin(angle), C = 1 - c;
    Placement p{name,
                {{c + k.x * k.x * C, k.x * k.y * C - k.z * s, k.x * k.z * C + k.y * s},
                 {k.y * k.x * C + k.z * s, c + k.y * k.y * C, k.y * k.z * C - k.x * s},
                 {k.z * k.x * C - k.y * s, k.z * k.y * C + k.x * s, c + k.z * k.z * C}},
                shift,
                0};
    p.unit = float(ulpAt(std::fmax(maxComponent(abs(shift)), 1.0)));
    return p;
}

const std::vector<Placement>& placements() {
    static const std::vector<Placement> all = {
        makePlacement("origin", {0, 0, 1}, 0, {0, 0, 0}),
        // 1e5 from the origin; the rotation takes the canonical z axis to an oblique direction.
        makePlacement("far-oblique", {0.37, -0.61, 0.70}, 1.2345, {70001.3, -58003.7, 41002.9}),
    };
    return all;
}

void CaseLog::report() const {
    std::printf(
        "[ metric   ] %-38s rays %5d hits %5d band %4d | t %5.3f (%5.2f of t)  point %5.3f  residual %5.3f ulp | "
        "normal %.1e rad\n",
        name.c_str(), rays, hits, ambiguous, maxTUlps, maxTOwnUlps, maxPointUlps, maxResidualUlps, maxNormalRad);
    ::testing::Test::RecordProperty(name + ".t_ulps", std::to_string(maxTUlps));
    ::testing::Test::RecordProperty(name + ".residual_ulps", std::to_string(maxResidualUlps));
    ::testing::Test::RecordProperty(name + ".normal_rad", std::to_string(maxNormalRad));
    ::testing::Test::RecordProperty(name + ".point_ulps", std::to_string(maxPointUlps));
    ::testing::Test::RecordProperty(name + ".t_ulps_of_t", std::to_string(maxTOwnUlps));
}

Vec3d Rng::direction() {
    for (;;) {
        const Vec3d v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
        const double l2 = dot(v, v);
        if (l2 > 1e-6 && l2 <= 1) return v / std::sqrt(l2);
    }
}

}  // namespace penumbra::test
