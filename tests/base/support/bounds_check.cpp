#include "support/bounds_check.h"

#include <algorithm>
#include <cmath>

namespace penumbra::test {

namespace {

V3L unitL(const V3L& v) { return v / std::sqrt(dot(v, v)); }

// Two unit vectors completing a to an orthonormal basis.
void basis(const V3L& a, V3L& u, V3L& v) {
    const V3L e = std::fabs(a.x) < 0.6L ? V3L(1, 0, 0) : V3L(0, 1, 0);
    u = unitL(cross(a, e));
    v = cross(a, u);
}

// Half-extent along world axis i of a circle of radius 1 perpendicular to unit a.
long double halfExtent(const V3L& a, int i) { return std::sqrt(std::max(0.0L, 1 - a[i] * a[i])); }

void finish(const Bounds3& box, const V3L& lo, const V3L& hi, BoxStats& stats) {
    long double extent = 0;
    for (int i = 0; i < 3; ++i) extent = std::max(extent, hi[i] - lo[i]);
    for (int i = 0; i < 3; ++i) {
        const long double excessLo = lo[i] - box.lo[i], excessHi = box.hi[i] - hi[i];
        for (const auto& [excess, face] : {std::pair{excessLo, lo[i]}, std::pair{excessHi, hi[i]}}) {
            const double unit = ulpAt(std::max(double(std::fabs(face)), double(extent)));
            stats.maxExcessUlps = std::max(stats.maxExcessUlps, double(excess) / unit);
            // The fraction only where the box is resolved: 3 ulps below 0.1% of its extent.
            if (3 * unit < 1e-3 * extent)
                stats.maxExcessFraction = std::max(stats.maxExcessFraction, double(excess / extent));
            if (excess > 0.01L * extent + 3 * unit) ++stats.loose;
        }
    }
}

void contain(const Bounds3& box, const V3L& p, BoxStats& stats) {
    ++stats.samples;
    for (int i = 0; i < 3; ++i)
        if (p[i] < box.lo[i] || p[i] > box.hi[i]) {
            ++stats.outside;
            return;
        }
}

}  // namespace

void checkFrustumBox(const Bounds3& box, const Vec3& base, const Vec3& top, float r0, float r1, Rng& rng, int samples,
                     BoxStats& stats) {
    const V3L b(base), t(top), axis = t - b;
    const long double H = std::sqrt(dot(axis, axis));
    const V3L a = axis / H;
    V3L u, v;
    basis(a, u, v);
    for (int k = 0; k < samples; ++k) {
        const long double phi = rng.uniform(0, 2 * M_PI);
        const V3L radial = u * std::cos(phi) + v * std::sin(phi);
        const double which = rng.uniform();
        V3L p;
        if (which < 0.25) {  // a rim: where the box is touched
            const bool atTop = which < 0.125;
            p = (atTop ? t : b) + radial * (long double)(atTop ? r1 : r0);
        } else if (which < 0.75) {
            const long double s = rng.uniform();
            p = b + a * (s * H) + radial * (r0 + (r1 - (long double)r0) * s);
        } else {
            const bool atTop = which < 0.875;
            p = (atTop ? t : b) + radial * ((long double)(atTop ? r1 : r0) * std::sqrt((long double)rng.uniform()));
        }
        contain(box, p, stats);
    }
    V3L lo, hi;
    for (int i = 0; i < 3; ++i) {
        const long double e = halfExtent(a, i);
        lo[i] = std::min(b[i] - r0 * e, t[i] - r1 * e);
        hi[i] = std::max(b[i] + r0 * e, t[i] + r1 * e);
    }
    finish(box, lo, hi, stats);
}

void checkSphereBox(const Bounds3& box, const Vec3& centre, float r, Rng& rng, int samples, BoxStats& stats) {
    const V3L c(centre);
    for (int k = 0; k < samples; ++k) {
        V3L d = unitL(V3L(rng.direction()));
        if (k % 6 == 0) {  // every sixth sample at an axis extreme, where the box is touched
            d = V3L(0, 0, 0);
            d[k / 6 % 3] = (k / 18) % 2 ? 1 : -1;
        }
        contain(box, c + d * (long double)r, stats);
    }
    finish(box, c - V3L(r, r, r), c + V3L(r, r, r), stats);
}

void checkDiskBox(const Bounds3& box, const Vec3& centre, const Vec3& normal, float r, Rng& rng, int samples,
                  BoxStats& stats) {
    const V3L c(centre), n = unitL(V3L(normal));
    V3L u, v;
    basis(n, u, v);
    for (int k = 0; k < samples; ++k) {
        const long double phi = rng.uniform(0, 2 * M_PI);
        const long double rho = k % 2 ? (long double)r : r * std::sqrt((long double)rng.uniform());
        contain(box, c + (u * std::cos(phi) + v * std::sin(phi)) * rho, stats);
    }
    V3L lo, hi;
    for (int i = 0; i < 3; ++i) {
        lo[i] = c[i] - r * halfExtent(n, i);
        hi[i] = c[i] + r * halfExtent(n, i);
    }
    finish(box, lo, hi, stats);
}

}  // namespace penumbra::test
