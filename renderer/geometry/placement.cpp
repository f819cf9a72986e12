#include "geometry/placement.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "math/float_error.h"

namespace penumbra {

namespace {

constexpr double kFloatMax = std::numeric_limits<float>::max();

// Rounds a double bound up to a float that is at least as large.
float roundUp(double x) {
    const float f = float(x);
    return double(f) >= x ? f : nextFloatUp(f);
}

}  // namespace

std::optional<Placement> Placement::fromRows(const std::array<float, 12>& rows, std::string& problem) {
    double a[3][3];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) a[r][c] = rows[4 * r + c];
    // The inverse by cofactors, in double: exact enough that rounding it to float is the only error.
    const double cof[3][3] = {
        {a[1][1] * a[2][2] - a[1][2] * a[2][1], a[0][2] * a[2][1] - a[0][1] * a[2][2], a[0][1] * a[1][2] - a[0][2] * a[1][1]},
        {a[1][2] * a[2][0] - a[1][0] * a[2][2], a[0][0] * a[2][2] - a[0][2] * a[2][0], a[0][2] * a[1][0] - a[0][0] * a[1][2]},
        {a[1][0] * a[2][1] - a[1][1] * a[2][0], a[0][1] * a[2][0] - a[0][0] * a[2][1], a[0][0] * a[1][1] - a[0][1] * a[1][0]}};
    const double det = a[0][0] * cof[0][0] + a[0][1] * cof[1][0] + a[0][2] * cof[2][0];
    if (!(det != 0) || !std::isfinite(det)) {
        problem = "the matrix is singular (determinant 0): it flattens the prototype";
        return std::nullopt;
    }
    double norm = 0, normInv = 0;
    Placement p;
    p.m_ = rows;
    for (int r = 0; r < 3; ++r) {
        double row = 0, rowInv = 0;
        for (int c = 0; c < 3; ++c) {
            const double inv = cof[r][c] / det;
            if (!(std::abs(inv) <= kFloatMax)) {
                problem = "the matrix's inverse is beyond float range (the scale is too small)";
                return std::nullopt;
            }
            p.mInv_[3 * r + c] = float(inv);
            row += std::abs(a[r][c]);
            rowInv += std::abs(inv);
        }
        norm = std::max(norm, row);
        normInv = std::max(normInv, rowInv);
    }
    if (norm * normInv > kMaxCondition) {
        char condition[32];
        std::snprintf(condition, sizeof condition, "%.3g", norm * normInv);
        problem = std::string("the matrix is too close to singular (condition number ") + condition +
                  ", at most 1e6): scales differing by more than a factor of 10^6 across axes lose precision";
        return std::nullopt;
    }
    return p;
}

Vec3d Placement::apply(const Vec3d& x) const {
    return {m_[0] * x.x + m_[1] * x.y + m_[2] * x.z, m_[4] * x.x + m_[5] * x.y + m_[6] * x.z,
            m_[8] * x.x + m_[9] * x.y + m_[10] * x.z};
}

Ray Placement::objectRay(const Ray& world) const {
    // In double, from the origin relative to t: the object-space origin is the float nearest
    // M⁻¹(o − t) up to the rounding of M⁻¹ itself.
    const Vec3d o(double(world.o.x) - m_[3], double(world.o.y) - m_[7], double(world.o.z) - m_[11]);
    const Vec3d d(world.d);
    const auto& n = mInv_;
    Ray ray;
    ray.o = Vec3(Vec3d(n[0] * o.x + n[1] * o.y + n[2] * o.z, n[3] * o.x + n[4] * o.y + n[5] * o.z,
                       n[6] * o.x + n[7] * o.y + n[8] * o.z));
    ray.d = Vec3(Vec3d(n[0] * d.x + n[1] * d.y + n[2] * d.z, n[3] * d.x + n[4] * d.y + n[5] * d.z,
                       n[6] * d.x + n[7] * d.y + n[8] * d.z));
    ray.tMin = world.tMin;  // t keeps its meaning: o + t·d maps to o' + t·d'
    ray.tMax = world.tMax;
    return ray;
}

void Placement::pointToWorld(Vec3 p, Vec3 pError, Vec3& pWorld, Vec3& pErrorWorld) const {
    const Vec3d t(m_[3], m_[7], m_[11]);
    const Vec3d exact = apply(Vec3d(p)) + t;
    pWorld = Vec3(exact);
    // In object space the point is uncertain by its own bound and by what a ray leaving it loses
    // on the way back in (objectRay): M⁻¹'s rounding, relative 2⁻²⁴ of |M⁻¹|·|x − t|, and the
    // rounding of the result, 2⁻²⁴|x|. M maps that box to |M|·box; then pWorld's own rounding.
    const auto& n = mInv_;
    const Vec3d rel = abs(Vec3d(pWorld) - t);
    const Vec3d inverseTerm(std::abs(n[0]) * rel.x + std::abs(n[1]) * rel.y + std::abs(n[2]) * rel.z,
                            std::abs(n[3]) * rel.x + std::abs(n[4]) * rel.y + std::abs(n[5]) * rel.z,
                            std::abs(n[6]) * rel.x + std::abs(n[7]) * rel.y + std::abs(n[8]) * rel.z);
    const Vec3d box = Vec3d(pError) + (inverseTerm + abs(Vec3d(p))) * double(gamma(2));
    const Vec3d mapped(std::abs(m_[0]) * box.x + std::abs(m_[1]) * box.y + std::abs(m_[2]) * box.z,
                       std::abs(m_[4]) * box.x + std::abs(m_[5]) * box.y + std::abs(m_[6]) * box.z,
                       std::abs(m_[8]) * box.x + std::abs(m_[9]) * box.y + std::abs(m_[10]) * box.z);
    // 1e-15: the double arithmetic above, relative to the magnitudes it summed.
    const Vec3d bound = mapped + abs(exact) * double(gamma(1)) + (abs(exact) + abs(t)) * 1e-15;
    pErrorWorld = {roundUp(bound.x), roundUp(bound.y), roundUp(bound.z)};
}

Vec3 Placement::vectorToWorld(const Vec3& v) const { return Vec3(apply(Vec3d(v))); }

Vec3 Placement::normalToWorld(const Vec3& nObject) const {
    const auto& n = mInv_;
    const Vec3d v(nObject);
    const Vec3d w(n[0] * v.x + n[3] * v.y + n[6] * v.z, n[1] * v.x + n[4] * v.y + n[7] * v.z,
                  n[2] * v.x + n[5] * v.y + n[8] * v.z);
    return Vec3(normalize(w));
}

Matrix3 Placement::objectFromWorld() const {
    Matrix3 m;
    for (int r = 0; r < 3; ++r) m.rows[r] = {mInv_[3 * r], mInv_[3 * r + 1], mInv_[3 * r + 2]};
    return m;
}

Bounds3 Placement::boundsToWorld(const Bounds3& box) const {
    if (box.isEmpty()) return box;
    const Vec3d t(m_[3], m_[7], m_[11]);
    Vec3d lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
             std::numeric_limits<double>::infinity());
    Vec3d hi = -lo;
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3d c((corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y,
                      (corner & 4) ? box.hi.z : box.lo.z);
        const Vec3d w = apply(c) + t;
        lo = min(lo, w);
        hi = max(hi, w);
    }
    Bounds3 out;
    for (int i = 0; i < 3; ++i) {
        out.lo[i] = -roundUp(-lo[i]);
        out.hi[i] = roundUp(hi[i]);
    }
    return out;
}

bool Placement::isIdentity() const {
    static constexpr std::array<float, 12> kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
    return m_ == kIdentity;
}

}  // namespace penumbra
