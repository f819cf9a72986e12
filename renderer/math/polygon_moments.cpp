#include "math/polygon_moments.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

// Derivation (Arvo 1995, by the divergence theorem on the unit sphere S²). For unit w write
// h(u) = w·u. The tangential field X = hᵐ·(v − (v·u)u) has surface divergence
//   div X = m (w·v) hᵐ⁻¹ − (m + 2) hᵐ (v·u),
// so over a spherical polygon A with outward edge conormals νᵢ
//   ∫_A hᵐ (v·u) dσ = [m (w·v) τᵐ⁻¹ − Σᵢ (v·νᵢ) Iᵢᵐ] / (m + 2),                      (1)
// with the single-axis moment τᵏ = ∫_A hᵏ dσ and the edge integral Iᵢᵐ = ∫ hᵐ ds along edge
// i. Taking v = w in (1) gives τᵏ's own recurrence τᵏ = [(k−1) τᵏ⁻² − Σᵢ (w·νᵢ) Iᵢᵏ⁻¹]/(k+1)
// from τ⁰ = Ω (the solid angle; τ⁻¹ is never needed, its factor is 0). Along edge i,
// parametrised by the angle θ ∈ [0, Θᵢ] from its first vertex uᵢ in the edge's plane,
// h = g(θ) = a cos θ + b sin θ with g'' = −g and g² + g'² = c² = a² + b², so integrating
// d(gᵐ⁻¹g')/dθ gives Iᵐ = [(m−1) c² Iᵐ⁻² − gᵐ⁻¹g' |₀^Θ] / m from I⁰ = Θ and
// I¹ = g'(0) − g'(Θ). All three recurrences run upward with factors below 1, so they are
// stable; each is exact for the clamped integrand because the polygon is clipped first to
// the half-spaces where both cosines are positive. The integrand in the header is (1) with
// w = r and v = n.

namespace {

// Sutherland–Hodgman against the plane dot(n, x - p) >= 0; returns the vertex count of `out`,
// which has room for count + 1 vertices.
int clipToHalfSpace(const Vec3d& p, const Vec3d& n, const Vec3d* poly, int count, Vec3d* out) {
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

// Solid angle of a convex spherical polygon: a fan of triangles from u[0], each by Van
// Oosterom and Strackee's formula (accurate for small triangles, unlike the angle excess).
double convexSolidAngle(const Vec3d* u, int count) {
    double omega = 0;
    for (int j = 1; j + 1 < count; ++j) {
        const double triple = std::abs(dot(u[0], cross(u[j], u[j + 1])));
        const double denominator = 1 + dot(u[0], u[j]) + dot(u[j], u[j + 1]) + dot(u[j + 1], u[0]);
        omega += 2 * std::atan2(triple, denominator);
    }
    return omega;
}

// The unit directions from p to each vertex: the polygon projected onto the unit sphere about p.
void toUnitSphere(const Vec3d& p, const Vec3d* poly, int count, Vec3d* u) {
    for (int i = 0; i < count; ++i) u[i] = normalize(poly[i] - p);
}

// The great-circle arc from uᵢ to uⱼ: c = uᵢ × uⱼ (|c| = sin Θ, c/|c| the edge plane's unit
// normal Γ) and its angle Θ, the parts both Lambert's formula and the moment recurrences need.
struct Arc {
    Vec3d c;
    double sinTheta, cosTheta, theta;
};

// False for an edge seen end-on (sin Θ = 0), which contributes nothing to any edge integral.
bool arcBetween(const Vec3d& ui, const Vec3d& uj, Arc& arc) {
    arc.c = cross(ui, uj);
    arc.sinTheta = length(arc.c);
    if (arc.sinTheta == 0) return false;
    arc.cosTheta = std::clamp(dot(ui, uj), -1.0, 1.0);
    // atan2 keeps Θ accurate for tiny angles where acos loses all digits.
    arc.theta = std::atan2(arc.sinTheta, arc.cosTheta);
    return true;
}

// One edge's part of the recurrences (see the derivation above), w = r.
struct EdgeTerms {
    double I;            // Iᵐ at the current order m
    double c2;           // a² + b²
    double a, b;         // g(0), g'(0)
    double gEnd, dgEnd;  // g(Θ), g'(Θ)
    double aPower, endPower;  // g(0)ᵐ⁺¹, g(Θ)ᵐ⁺¹
    double nGamma, rGamma;    // n·Γ, r·Γ for the unit edge-plane normal Γ
};

}  // namespace

double polygonPhongMoment(const Vec3d& p, const Vec3d& n, const Vec3d& r, int exponent, const Vec3d* vertices,
                          int count) {
    count = std::min(count, kMaxPolygonVertices);
    if (exponent < 0) return 0.0;
    Vec3d above[kMaxPolygonVertices + 1], both[kMaxPolygonVertices + 2];
    int m = clipToHalfSpace(p, n, vertices, count, above);
    if (m < 3) return 0.0;
    // Lambert's case (r = n) is clipped already.
    if (r == n)
        std::copy(above, above + m, both);
    else
        m = clipToHalfSpace(p, r, above, m, both);
    if (m < 3) return 0.0;

    Vec3d u[kMaxPolygonVertices + 2];
    toUnitSphere(p, both, m, u);
    // The sign s with outward conormals ν = −s·Γ: Γ = uᵢ × uᵢ₊₁ / |…| points into the polygon
    // when the vertices turn counter-clockwise seen from outside the sphere, which is when
    // their Newell normal points along the polygon's mean direction.
    Vec3d newell, centre;
    for (int i = 0; i < m; ++i) {
        newell += cross(u[i], u[(i + 1) % m]);
        centre += u[i];
    }
    const double s = dot(newell, centre) >= 0 ? 1.0 : -1.0;

    const bool odd = exponent % 2 == 1;
    EdgeTerms edges[kMaxPolygonVertices + 2];
    int edgeCount = 0;
    for (int i = 0; i < m; ++i) {
        const Vec3d& ui = u[i];
        const Vec3d& uj = u[(i + 1) % m];
        Arc arc;
        if (!arcBetween(ui, uj, arc)) continue;
        const Vec3d gamma = arc.c / arc.sinTheta;
        const Vec3d t = cross(gamma, ui);  // unit, in the edge's plane, from uᵢ toward uᵢ₊₁
        EdgeTerms& e = edges[edgeCount++];
        e.a = dot(r, ui);
        e.b = dot(r, t);
        e.c2 = e.a * e.a + e.b * e.b;
        e.gEnd = dot(r, uj);
        e.dgEnd = -e.a * arc.sinTheta + e.b * arc.cosTheta;
        e.I = odd ? e.b - e.dgEnd : arc.theta;
        e.aPower = odd ? e.a * e.a : e.a;
        e.endPower = odd ? e.gEnd * e.gEnd : e.gEnd;
        e.nGamma = dot(n, gamma);
        e.rGamma = dot(r, gamma);
    }

    // τ at order k = m − 1 as the edge integrals climb m in steps of two to the exponent.
    double tau = odd ? convexSolidAngle(u, m) : 0.0;
    for (int order = odd ? 1 : 0; order + 2 <= exponent; order += 2) {
        const int k = order + 1;
        double boundary = 0;
        for (int i = 0; i < edgeCount; ++i) boundary += edges[i].rGamma * edges[i].I;
        tau = ((k - 1) * tau + s * boundary) / (k + 1);
        for (int i = 0; i < edgeCount; ++i) {
            EdgeTerms& e = edges[i];
            e.I = ((order + 1) * e.c2 * e.I - e.endPower * e.dgEnd + e.aPower * e.b) / (order + 2);
            e.aPower *= e.a * e.a;
            e.endPower *= e.gEnd * e.gEnd;
        }
    }
    double boundary = 0;
    for (int i = 0; i < edgeCount; ++i) boundary += edges[i].nGamma * edges[i].I;
    const double moment = (exponent * dot(r, n) * tau + s * boundary) / (exponent + 2);
    return std::max(0.0, moment);
}

// Lambert's formula itself rather than the order-0 moment about n (the same quantity): no second
// clip, no orientation pass, no recurrence terms — a third fewer instructions per call, and the
// ratio estimator calls it once per shading point and light.
double polygonProjectedSolidAngle(const Vec3d& p, const Vec3d& n, const Vec3d* vertices, int count) {
    count = std::min(count, kMaxPolygonVertices);
    Vec3d above[kMaxPolygonVertices + 1];
    const int m = clipToHalfSpace(p, n, vertices, count, above);
    if (m < 3) return 0.0;
    Vec3d u[kMaxPolygonVertices + 1];
    toUnitSphere(p, above, m, u);
    // Σ θᵢ (n·Γᵢ) has one sign for the clipped (convex) polygon, set by its winding.
    double sum = 0;
    for (int i = 0; i < m; ++i) {
        Arc arc;
        if (arcBetween(u[i], u[(i + 1) % m], arc)) sum += arc.theta * (dot(n, arc.c) / arc.sinTheta);
    }
    return 0.5 * std::abs(sum);
}

}  // namespace penumbra
