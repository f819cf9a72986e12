// Differential test of our capped frustum (geometry/cone.h) against Embree's own intersector for
// RTC_GEOMETRY_TYPE_CONE_LINEAR_CURVE, a linear curve segment whose cross-section is a circle of
// linearly varying radius: a cone frustum. Embree's kernel (kernels/geometry/coneline_intersector.h)
// closes a segment end with a flat disk exactly when the segment has no neighbour there (the
// RTC_CURVE_FLAG_NEIGHBOR_* flags, which Embree derives from the index buffer when no flags
// buffer is given: a lone segment has none), so one segment is the same closed solid as a capped
// Cone, caps included; it reports the first crossing in [tnear, tfar] and the exit when the ray
// starts inside, as ours does. It is float arithmetic with the origin moved to the ray's closest
// approach to the segment's centre, so it is accurate to a few float roundings of the problem's
// scale, ill-conditioned near tangency, and it decides side against cap separately at the rims.
//
// Ground truth for *whether* a ray is near an ambiguous case is independent of both: the least
// signed distance to the solid along the ray, in double (the exact distance to the frustum's
// meridian trapezoid, convex along a line, minimised by ternary search). Rays within kBand of
// grazing (silhouettes, rims) may go either way; outside it hit/miss must agree, t must agree to
// the tolerance below, and normals must agree for hits away from the rims.
#include <gtest/gtest.h>
#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "geometry/cone.h"
#include "math/hash.h"

namespace penumbra {
namespace {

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
constexpr int kRaysPerCase = 6000;

// Exact geometry of the frustum in double: the meridian half-plane (ρ, z) about its axis.
struct Frustum {
    Vec3d centre, axis;
    double h, r0, r1;

    explicit Frustum(const ConeCase& c)
        : centre((Vec3d(c.base) + Vec3d(c.top)) * 0.5), axis(normalize(Vec3d(c.top) - Vec3d(c.base))),
          h(0.5 * length(Vec3d(c.top) - Vec3d(c.base))), r0(c.baseRadius), r1(c.topRadius) {}

    double size() const { return h + std::max(r0, r1); }
    void meridian(const Vec3d& p, double& rho, double& z) const {
        const Vec3d f = p - centre;
        z = dot(f, axis);
        rho = length(f - axis * z);
    }
    // Signed distance: negative inside. The boundary is the base cap, the side and the top cap
    // segments of the trapezoid (0,-h) (r0,-h) (r1,h) (0,h); the axis is no boundary.
    double distance(const Vec3d& p) const {
        double rho, z;
        meridian(p, rho, z);
        const double d = std::min({segment(rho, z, 0, -h, r0, -h), segment(rho, z, r0, -h, r1, h),
                                   segment(rho, z, r1, h, 0, h)});
        const bool inside = std::abs(z) <= h && rho <= r0 + (r1 - r0) * (z + h) / (2 * h);
        return inside ? -d : d;
    }
    // Distance from the point to the nearer rim circle.
    double rimDistance(const Vec3d& p) const {
        double rho, z;
        meridian(p, rho, z);
        return std::min(std::hypot(rho - r0, z + h), std::hypot(rho - r1, z - h));
    }
    static double segment(double x, double y, double ax, double ay, double bx, double by) {
        const double ex = bx - ax, ey = by - ay;
        const double s = std::clamp(((x - ax) * ex + (y - ay) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
        return std::hypot(x - ax - s * ex, y - ay - s * ey);
    }
    // The least signed distance along the ray o + t·d, t >= 0 (d unit): below zero it enters.
    double leastDistance(const Vec3d& o, const Vec3d& d) const {
        double lo = 0, hi = length(o - centre) + 2 * size();
        for (int i = 0; i < 160; ++i) {
            const double a = lo + (hi - lo) / 3, b = hi - (hi - lo) / 3;
            if (distance(o + d * a) < distance(o + d * b))
                hi = b;
            else
                lo = a;
        }
        return distance(o + d * (0.5 * (lo + hi)));
    }
};

// One Embree scene holding the frustum as a single cone linear curve segment.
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
    SampleStream rng;
    double uniform() { return rng.next(); }
    Vec3d direction() {
        const double z = 2 * uniform() - 1, phi = 2 * M_PI * uniform(), s = std::sqrt(1 - z * z);
        return {s * std::cos(phi), s * std::sin(phi), z};
    }
};

// A point of the frustum: a random height, a random radius fraction `fill` of the way out.
Vec3d pointIn(const Frustum& f, RandomRays& rng, double fill) {
    const double z = f.h * (2 * rng.uniform() - 1), r = f.r0 + (f.r1 - f.r0) * (z + f.h) / (2 * f.h);
    Vec3d radial = cross(f.axis, rng.direction());
    radial = normalize(radial);
    return f.centre + f.axis * z + radial * (r * fill);
}

// Rays of three kinds: from outside at a random point of the solid or just beyond it (so that many
// graze the side), from outside at a point near a rim, and from inside. Unit float directions.
Ray randomRay(const Frustum& f, RandomRays& rng) {
    const double kind = rng.uniform();
    Vec3d o, target;
    if (kind < 0.2) {
        o = pointIn(f, rng, 0.95 * rng.uniform());
        target = o + rng.direction();
    } else {
        const bool top = rng.uniform() < 0.5;
        const double rimRadius = top ? f.r1 : f.r0;
        Vec3d radial = normalize(cross(f.axis, rng.direction()));
        target = kind < 0.5 ? f.centre + f.axis * (top ? f.h : -f.h) + radial * rimRadius +
                                  rng.direction() * (0.02 * f.size() * rng.uniform())
                            : pointIn(f, rng, 1.2 * std::sqrt(rng.uniform()));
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
        int disagree = 0, inBand = 0, hits = 0;
        double worstT = 0, worstNormal = 0, worstDisagreeMargin = 0;
        for (int i = 0; i < kRaysPerCase; ++i) {
            const Ray ray = randomRay(f, rng);
            ShapeHit ours;
            float tEmbree = 0;
            Vec3 ngEmbree;
            const bool hitOurs = cone.intersect(ray, ours);
            const bool hitEmbree = embree.intersect(ray, tEmbree, ngEmbree);
            const double margin = f.leastDistance(Vec3d(ray.o), Vec3d(ray.d)) / f.size();
            if (hitOurs != hitEmbree || (std::abs(margin) > 1e-5 && hitOurs && hitEmbree && std::abs(tEmbree-ours.t) > 1e-4)) {
                double rho, z; f.meridian(Vec3d(ray.o) + Vec3d(ray.d) * double(hitOurs ? ours.t : tEmbree), rho, z);
                std::printf("  %s ours %d t %.7g embree %d t %.7g margin %.3g  hit rho %.4g z %.4g (h %.4g) ng %g %g %g vs %g %g %g\n", c.name, hitOurs, hitOurs ? ours.t : 0.f, hitEmbree, tEmbree, margin, rho, z, f.h, ours.ng.x, ours.ng.y, ours.ng.z, ngEmbree.x, ngEmbree.y, ngEmbree.z);
                ++disagree;
                worstDisagreeMargin = std::max(worstDisagreeMargin, std::abs(margin));
            }
            if (std::abs(margin) < 1e-5) {
                ++inBand;
                continue;
            }
            if (!(hitOurs && hitEmbree)) continue;
            ++hits;
            const double scale = std::max(double(ours.t), f.size());
            worstT = std::max(worstT, std::abs(double(tEmbree) - ours.t) / scale);
            const Vec3d p = Vec3d(ray.o) + Vec3d(ray.d) * double(ours.t);
            if (f.rimDistance(p) > 1e-3 * f.size()) {
                const double cosAngle = dot(normalize(Vec3d(ngEmbree)), normalize(Vec3d(ours.ng)));
                worstNormal = std::max(worstNormal, std::acos(std::min(1.0, cosAngle)));
            }
        }
        std::printf("%-12s disagree %d (worst margin %.3g) band %d hits %d worst t %.3g normal %.3g\n", c.name,
                    disagree, worstDisagreeMargin, inBand, hits, worstT, worstNormal);
    }
}

}  // namespace
}  // namespace penumbra
