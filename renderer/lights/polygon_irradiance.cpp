#include "lights/polygon_irradiance.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

namespace {

// Sutherland–Hodgman against the plane dot(n, x - p) >= 0; returns the vertex count of `out`.
int clipToHemisphere(const Vec3d& p, const Vec3d& n, const Vec3d* poly, int count, Vec3d* out) {
    int m = 0;
    for (int i = 0; i < count; ++i) {
        const Vec3d& a = poly[i];
        const Vec3d& b = poly[(i + 1) % count];
        const double da = dot(n, a - p), db = dot(n, b - p);
        if (da >= 0) out[m++] = a;
        if ((da >= 0) != (db >= 0)) out[m++] = a + (b - a) * (da / (da - db));
    }
    return m;
}

}  // namespace

double polygonProjectedSolidAngle(const Vec3d& p, const Vec3d& n, const Vec3d* vertices, int count) {
    if (count > kMaxPolygonVertices) count = kMaxPolygonVertices;
    Vec3d clipped[kMaxPolygonVertices + 1];
    const int m = clipToHemisphere(p, n, vertices, count, clipped);
    if (m < 3) return 0.0;
    double sum = 0;
    for (int i = 0; i < m; ++i) {
        const Vec3d ui = normalize(clipped[i] - p);
        const Vec3d uj = normalize(clipped[(i + 1) % m] - p);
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
