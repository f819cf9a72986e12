// Differential test of our capped frustum (geometry/cone.h) against Embree's own intersector for
// RTC_GEOMETRY_TYPE_CONE_LINEAR_CURVE, a linear curve segment whose cross-section is a circle of
// linearly varying radius: a cone frustum. Embree's kernel (kernels/geometry/coneline_intersector.h)
// closes a segment end with a flat disk exactly when the segment has no neighbour there (the
// RTC_CURVE_FLAG_NEIGHBOR_* flags, which Embree derives from the index buffer when no flags buffer
// is given: a lone segment has none). So one segment is the same closed solid as a capped Cone,
// caps included (the normals compared below include cap hits: Ng = ∓(p1 − p0) there). It reports
// the first crossing in [tnear, tfar], the exit when the ray starts inside, as ours does.
//
// Embree works in float with the ray origin moved to its closest approach to the segment's
// centre, so its errors are some tens of float roundings of the problem's numbers; it decides
// side against caps separately at the rims, and it degrades near an apex (r → 0). Ground truth
// for which rays are ambiguous comes from neither intersector: the least signed distance to the
// solid along the ray, in double (the exact distance to the frustum's meridian trapezoid, convex
// along a line, minimised by golden-section search), and the crossing from bisection of it.
//
// Scale: S = |o − centre| + max|centre_i| + size, the largest numbers either float intersector
// rounds; ε = 2^-24. Measured over these rays: our t is within 0.8 ε·S of the double crossing;
// Embree's t within 21-62 ε·S of ours for the frustums with two rims, 143 for the pointed one
// outside its apex zone (relative to t: ~1e-6 for t of order S, up to 5e-4 for rays that start
// just off the surface). Embree's normals are within 1e-4 rad of ours away from rims, 3.3e-4 rad
// on the pointed cone. Within 0.05·size of an apex Embree's t is off by up to 3e3 ε·S and it
// misses rays that pass 1e3 ε·S inside the solid, so such rays are checked against the double
// oracle only. The tolerances below sit a factor of 2-3 above what is measured.
#include <gtest/gtest.h>
#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/cone.h"
#include "math/hash.h"

namespace penumbra {
namespace {

constexpr double kEps = 0x1p-24;
constexpr double kBand = 64;             // ε·S: closer to grazing than this, either answer is right
constexpr double kOursT = 2;             // ε·S: our t against the double crossing
constexpr double kEmbreeT = 256;         // ε·S: Embree's t against ours
constexpr double kEmbreeNormal = 1e-3;   // rad, hits farther than kRimZone from a rim
constexpr double kRimZone = 1e-4;        // of size: side or cap is a coin toss this near a rim
constexpr double kApexZone = 0.05;       // of size: Embree is not compared this near an apex
constexpr int kRaysPerCase = 4000;

struct ConeCase {
    const char* name;
    Vec3 base, top;
    float baseRadius, topRadius;
};

// HARD_CASES' reference frustum K, then oblique, widening, far off, near-cylinder and pointed ones.
const ConeCase kCases[] = {
    {"K", {0, 0, 0}, {0, 0, 2}, 1, 0.5f},
    {"oblique", {1.2f, -0.4f, 0.7f}, {2.5f, 1.1f, -0.3f}, 0.6f, 0.25f},
    {"widening", {-0.5f, 2, 1}, {0.3f, 0.2f, 1.6f}, 0.2f, 0.9f},
    {"far", {100.5f, -40.25f, 60.125f}, {101.3f, -38.9f, 61}, 0.4f, 0.7f},
    {"nearCylinder", {-1, 0.5f, 0.2f}, {0.8f, 0.1f, 1.4f}, 0.5f, 0.5000005f},
    {"pointed", {0.3f, -1, 0.2f}, {-0.4f, 0.9f, 0.5f}, 0.7f, 0},
};

// The exact frustum in double, through the meridian half-plane (ρ, z) about its axis.
struct Frustum {
    Vec3d centre, axis;
    double h, r0, r1;

    explicit Frustum(const ConeCase& c)
        : centre((Vec3d(c.base) + Vec3d(c.top)) * 0.5), axis(normalize(Vec3d(c.top) - Vec3d(c.base))),
          h(0.5 * length(Vec3d(c.top) - Vec3d(c.base))), r0(c.baseRadius), r1(c.topRadius) {}

    double size() const { return h + std::max(r0, r1); }
    double radiusAt(double z) const { return r0 + (r1 - r0) * (z + h) / (2 * h); }
    void meridian(const Vec3d& p, double& rho, double& z) const {
        const Vec3d f = p - centre;
        z = dot(f, axis);
        rho = length(f - axis * z);
    }
    // Signed distance, negative inside: to the nearest of the base cap, side and top cap segments
    // of the trapezoid (0,-h) (r0,-h) (r1,h) (0,h) (the axis is no boundary).
    double distance(const Vec3d& p) const {
        double rho, z;
        meridian(p, rho, z);
        const double d = std::min({segment(rho, z, 0, -h, r0, -h), segment(rho, z, r0, -h, r1, h),
                                   segment(rho, z, r1, h, 0, h)});
        return std::abs(z) <= h && rho <= radiusAt(z) ? -d : d;
    }
    double rimDistance(const Vec3d& p) const {
        double rho, z;
        meridian(p, rho, z);
        return std::min(std::hypot(rho - r0, z + h), std::hypot(rho - r1, z - h));
    }
    // Distance from the ray o + t·d (t >= 0, d unit) to an apex; infinite when there is none.
    double apexDistance(const Vec3d& o, const Vec3d& d) const {
        if (r0 > 0 && r1 > 0) return INFINITY;
        const Vec3d apex = centre + axis * (r1 > 0 ? -h : h);
        return length(o + d * std::max(0.0, dot(apex - o, d)) - apex);
    }

    // Along the ray o + t·d (t >= 0, d unit): the least signed distance (below zero the ray meets
    // the solid) and, when it meets it, the first crossing of the surface.
    struct Along {
        double least, tCross;
    };
    Along along(const Vec3d& o, const Vec3d& d) const {
        auto at = [&](double t) { return distance(o + d * t); };
        const double end = length(o - centre) + 2 * size();
        // Golden-section search: the bracket shrinks by 0.618 a step, to 1e-18 of `end` after 90.
        const double g = (std::sqrt(5.0) - 1) / 2;
        double a = 0, b = end, x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = at(x1), f2 = at(x2);
        for (int i = 0; i < 90; ++i) {
            if (f1 < f2) {
                b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = at(x1);
            } else {
                a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = at(x2);
            }
        }
        const double tLeast = f1 < f2 ? x1 : x2;
        Along r{std::min(f1, f2), NAN};
        if (r.least >= 0) return r;
        // Convex along the line: one sign change, before tLeast (entering) or after it (leaving).
        const bool inside = at(0) < 0;
        double lo = inside ? tLeast : 0, hi = inside ? end : tLeast;
        for (int i = 0; i < 100; ++i) {
            const double m = 0.5 * (lo + hi);
            ((at(m) < 0) == inside ? lo : hi) = m;
        }
        r.tCross = 0.5 * (lo + hi);
        return r;
    }

  private:
    static double segment(double x, double y, double ax, double ay, double bx, double by) {
        const double ex = bx - ax, ey = by - ay;
        const double s = std::clamp(((x - ax) * ex + (y - ay) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
        return std::hypot(x - ax - s * ex, y - ay - s * ey);
    }
};

// An Embree device and scene holding the frustum as one cone linear curve segment.
class EmbreeCone {
  public:
    explicit EmbreeCone(const ConeCase& c) : device_(rtcNewDevice(nullptr)), scene_(rtcNewScene(device_)) {
        RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_CONE_LINEAR_CURVE);
        auto* v = static_cast<float*>(
            rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 2));
        auto* index = static_cast<unsigned*>(
            rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, sizeof(unsigned), 1));
        const float vertices[8] = {c.base.x, c.base.y, c.base.z, c.baseRadius, c.top.x, c.top.y, c.top.z, c.topRadius};
        std::copy(vertices, vertices + 8, v);
        index[0] = 0;
        rtcCommitGeometry(g);
        rtcAttachGeometry(scene_, g);
        rtcReleaseGeometry(g);
        rtcCommitScene(scene_);
    }
    ~EmbreeCone() {
        rtcReleaseScene(scene_);
        rtcReleaseDevice(device_);
    }
    EmbreeCone(const EmbreeCone&) = delete;
    EmbreeCone& operator=(const EmbreeCone&) = delete;
    bool valid() const { return rtcGetDeviceError(device_) == RTC_ERROR_NONE; }

    bool intersect(const Ray& ray, float& t, Vec3& ng) const {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        RTCRayHit rh{};
        rh.ray.org_x = ray.o.x;
        rh.ray.org_y = ray.o.y;
        rh.ray.org_z = ray.o.z;
        rh.ray.dir_x = ray.d.x;
        rh.ray.dir_y = ray.d.y;
        rh.ray.dir_z = ray.d.z;
        rh.ray.tnear = ray.tMin;
        rh.ray.tfar = ray.tMax;
        rh.ray.mask = ~0u;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene_, &context, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
        t = rh.ray.tfar;
        ng = {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z};
        return true;
    }

  private:
    RTCDevice device_;
    RTCScene scene_;
};

struct RandomRays {
    SampleStream stream;
    double uniform() { return stream.next(); }
    Vec3d direction() {
        const double z = 2 * uniform() - 1, phi = 2 * M_PI * uniform(), s = std::sqrt(1 - z * z);
        return {s * std::cos(phi), s * std::sin(phi), z};
    }
    Vec3d radial(const Frustum& f) { return normalize(cross(f.axis, direction())); }
};

// At a random height, `fill` of the way from the axis to the side.
Vec3d pointIn(const Frustum& f, RandomRays& rng, double fill) {
    const double z = f.h * (2 * rng.uniform() - 1);
    return f.centre + f.axis * z + rng.radial(f) * (f.radiusAt(z) * fill);
}

// 20 % from inside; 30 % from outside at a point within 0.02·size of a rim (an apex, for a
// pointed end); 50 % from outside at a point of the solid or up to 20 % beyond its side, so that
// many graze it. Origins 2-6 sizes away; unit float directions.
Ray randomRay(const Frustum& f, RandomRays& rng) {
    const double kind = rng.uniform();
    Vec3d o, target;
    if (kind < 0.2) {
        o = pointIn(f, rng, 0.95 * rng.uniform());
        target = o + rng.direction();
    } else {
        if (kind < 0.5) {
            const bool top = rng.uniform() < 0.5;
            target = f.centre + f.axis * (top ? f.h : -f.h) + rng.radial(f) * (top ? f.r1 : f.r0) +
                     rng.direction() * (0.02 * f.size() * rng.uniform());
        } else {
            target = pointIn(f, rng, 1.2 * std::sqrt(rng.uniform()));
        }
        o = target - rng.direction() * (f.size() * (2 + 4 * rng.uniform()));
    }
    Ray r;
    r.o = Vec3(o);
    r.d = Vec3(normalize(target - Vec3d(r.o)));
    return r;
}

TEST(CurveDifferential, CappedConeAgreesWithEmbreeConeLinearCurve) {
    for (const ConeCase& c : kCases) {
        const Frustum f(c);
        const Cone cone = Cone::make(c.base, c.top, c.baseRadius, c.topRadius, true);
        const EmbreeCone embree(c);
        ASSERT_TRUE(embree.valid()) << c.name;
        RandomRays rng{SampleStream(hashWords(0xc0e, uint64_t(&c - kCases)))};
        int compared = 0, apexOnly = 0;
        double worstEmbreeT = 0, worstNormal = 0;
        for (int i = 0; i < kRaysPerCase; ++i) {
            const Ray ray = randomRay(f, rng);
            const Vec3d o(ray.o), d(ray.d);
            const Frustum::Along truth = f.along(o, d);
            const double S = length(o - f.centre) + maxComponent(abs(f.centre)) + f.size();
            if (std::abs(truth.least) < kBand * kEps * S) continue;
            const bool hits = truth.least < 0;

            ShapeHit ours;
            ASSERT_EQ(cone.intersect(ray, ours), hits) << c.name << " ray " << i << ", least distance " << truth.least;
            if (hits) {
                EXPECT_NEAR(ours.t, truth.tCross, kOursT * kEps * S) << c.name << " ray " << i;
            }
            if (f.apexDistance(o, d) < kApexZone * f.size()) {
                ++apexOnly;
                continue;
            }

            float tEmbree = 0;
            Vec3 ngEmbree;
            ++compared;
            ASSERT_EQ(embree.intersect(ray, tEmbree, ngEmbree), hits) << c.name << " ray " << i;
            if (!hits) continue;
            worstEmbreeT = std::max(worstEmbreeT, std::abs(double(tEmbree) - ours.t) / (kEps * S));
            EXPECT_NEAR(tEmbree, ours.t, kEmbreeT * kEps * S) << c.name << " ray " << i;
            if (f.rimDistance(o + d * truth.tCross) > kRimZone * f.size()) {
                const double cosAngle = dot(normalize(Vec3d(ngEmbree)), normalize(Vec3d(ours.ng)));
                worstNormal = std::max(worstNormal, std::acos(std::min(1.0, cosAngle)));
            }
        }
        EXPECT_LT(worstNormal, kEmbreeNormal) << c.name;
        // Most rays must reach the comparison: a generator that only grazed would prove nothing.
        EXPECT_GT(compared, kRaysPerCase / 2) << c.name;
        testing::Test::RecordProperty(std::string(c.name) + "_embree_t_eps_S", std::to_string(worstEmbreeT));
        testing::Test::RecordProperty(std::string(c.name) + "_embree_normal_rad", std::to_string(worstNormal));
        testing::Test::RecordProperty(std::string(c.name) + "_apex_only", apexOnly);
    }
}

}  // namespace
}  // namespace penumbra
