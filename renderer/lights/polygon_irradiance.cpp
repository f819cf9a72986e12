#include "lights/polygon_irradiance.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

namespace {

// Sutherland–Hodgman against the plane dot(n, x - p) >= 0.
std::vector<Vec3d> clipToHemisphere(const Vec3d& p, const Vec3d& n, const std::vector<Vec3d>& poly) {
    std::vector<Vec3d> out;
    const size_t count = poly.size();
    for (size_t i = 0; i < count; ++i) {
        const Vec3d& a = poly[i];
        const Vec3d& b = poly[(i + 1) % count];
        const double da = dot(n, a - p), db = dot(n, b - p);
        if (da >= 0) out.push_back(a);
        if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
    }
    return out;
}

}  // namespace

double polygonProjectedSolidAngle(const Vec3d& p, const Vec3d& n, const std::vector<Vec3d>& vertices) {
    const std::vector<Vec3d> clipped = clipToHemisphere(p, n, vertices);
    if (clipped.size() < 3) return 0.0;
    double sum = 0;
    for (size_t i = 0; i < clipped.size(); ++i) {
        const Vec3d ui = normalize(clipped[i] - p);
        const Vec3d uj = normalize(clipped[(i + 1) % clipped.size()] - p);
        const Vec3d c = cross(ui, uj);
        const double sinTheta = length(c);
        if (sinTheta == 0) continue;  // an edge seen end-on contributes nothing
        // atan2 keeps θ accurate for tiny angles where acos loses all digits.
        const double theta = std::atan2(sinTheta, std::clamp(dot(ui, uj), -1.0, 1.0));
        sum += theta * dot(n, c / sinTheta);
    }
    return 0.5 * std::abs(sum);
}

}  // namespace penumbra
