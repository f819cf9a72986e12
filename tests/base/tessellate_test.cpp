// The tessellations of geometry/tessellate.h against the shapes they approximate: triangle counts,
// vertices on the true surface, outward winding (every face faces away from an interior point;
// the signed volume is the inscribed polyhedron's), closed meshes, and maxError against the
// largest radial gap measured over a barycentric grid of every triangle (vertices, edge
// midpoints and centroids included). Measurements are in double from the float vertices, with
// an independent axis (not the product's ShapeFrame); "float rounding" is 4·FLT_EPSILON of the
// largest coordinate, above the sqrt(3)/2 ulp a rounded vertex can move.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include "geometry/tessellate.h"

namespace penumbra {
namespace {

const int kBudgets[] = {32, 128, 512, 2048};

struct FrustumCase {
    const char* name;
    Vec3 base, top;
    float baseRadius, topRadius;
    bool caps;

    Tessellation tessellate(int triangles) const {
        return baseRadius == topRadius ? tessellateCylinder(base, top, baseRadius, caps, triangles)
                                       : tessellateCone(base, top, baseRadius, topRadius, caps, triangles);
    }
    Vec3d centre() const { return (Vec3d(base) + Vec3d(top)) * 0.5; }
    double height() const { return length(Vec3d(top) - Vec3d(base)); }
    double maxRadius() const { return std::max(baseRadius, topRadius); }
    double volume() const {
        const double r0 = baseRadius, r1 = topRadius;
        return M_PI * height() * (r0 * r0 + r0 * r1 + r1 * r1) / 3;
    }
    // Axial position z from the centre, distance ρ from the axis, and the true radius there.
    void local(const Vec3d& p, double& z, double& rho, double& radius) const {
        const Vec3d axis = normalize(Vec3d(top) - Vec3d(base));
        const Vec3d f = p - centre();
        z = dot(f, axis);
        rho = length(f - axis * z);
        radius = baseRadius + (topRadius - baseRadius) * (z / height() + 0.5);
    }
};

// Off the origin, oblique axes: a cylinder, frustums both ways up, pointed cones, an open tube.
const FrustumCase kFrustums[] = {
    {"cylinder", {1.5f, -0.5f, 2}, {0.3f, 1.7f, 2.8f}, 0.6f, 0.6f, true},
    {"frustum", {-2, 0.3f, 1}, {-1, 2, -0.5f}, 0.9f, 0.35f, true},
    {"widening", {0.5f, 3, -1}, {0.7f, 1, -1.5f}, 0.2f, 0.7f, true},
    {"pointed", {0, 0, 0}, {0.2f, 1.5f, 0.1f}, 0.5f, 0, true},
    {"pointedBase", {3, 1, 1}, {2, 1.2f, 1.9f}, 0, 0.4f, true},
    {"tube", {-1, -1, -1}, {1, 0.5f, -0.2f}, 0.3f, 0.3f, false},
};

const Vec3 kSphereCentre{0.4f, -1.2f, 3};
constexpr float kSphereRadius = 1.1f;
const Vec3 kDiskCentre{1, 2, 3}, kDiskNormal{0.3f, 1, -0.2f};
constexpr float kDiskRadius = 0.8f;

double roundingTolerance(const Tessellation& mesh) {
    double largest = 0;
    for (const Vec3& p : mesh.positions) largest = std::max(largest, double(maxComponent(abs(p))));
    return 4 * FLT_EPSILON * largest;
}

Vec3d vertex(const Tessellation& mesh, size_t triangle, int corner) {
    return Vec3d(mesh.positions[mesh.indices[3 * triangle + corner]]);
}
Vec3d faceNormal(const Tessellation& mesh, size_t t) {
    const Vec3d a = vertex(mesh, t, 0);
    return cross(vertex(mesh, t, 1) - a, vertex(mesh, t, 2) - a);
}

// Calls f on the points a + (i·(b - a) + j·(c - a))/12 of every triangle (i + j <= 12): the
// vertices, edge midpoints and centroid among them. f gets the triangle index and the point.
void forTrianglePoints(const Tessellation& mesh, const std::function<void(size_t, const Vec3d&)>& f) {
    constexpr int m = 12;
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const Vec3d a = vertex(mesh, t, 0), ab = vertex(mesh, t, 1) - a, ac = vertex(mesh, t, 2) - a;
        for (int i = 0; i <= m; ++i)
            for (int j = 0; i + j <= m; ++j) f(t, a + ab * (double(i) / m) + ac * (double(j) / m));
    }
}

double signedVolume(const Tessellation& mesh, const Vec3d& about) {
    double v = 0;
    for (size_t t = 0; t < mesh.triangleCount(); ++t)
        v += dot(vertex(mesh, t, 0) - about, cross(vertex(mesh, t, 1) - about, vertex(mesh, t, 2) - about));
    return v / 6;
}

// Directed edges: a closed, consistently wound mesh uses each one once and its reverse once.
struct EdgeCensus {
    int shared = 0;    // directed edges whose reverse is present
    int boundary = 0;  // directed edges without a reverse
    int repeated = 0;  // directed edges used more than once (inconsistent winding)
};
EdgeCensus edgeCensus(const Tessellation& mesh) {
    std::map<std::pair<uint32_t, uint32_t>, int> edges;
    for (size_t t = 0; t < mesh.triangleCount(); ++t)
        for (int e = 0; e < 3; ++e) ++edges[{mesh.indices[3 * t + e], mesh.indices[3 * t + (e + 1) % 3]}];
    EdgeCensus c;
    for (const auto& [edge, count] : edges) {
        if (count > 1) ++c.repeated;
        ++(edges.count({edge.second, edge.first}) ? c.shared : c.boundary);
    }
    return c;
}

TEST(Tessellate, TriangleCountsMatchTheBudget) {
    for (int n : kBudgets) {
        for (const FrustumCase& c : kFrustums) {
            const Tessellation mesh = c.tessellate(n);
            EXPECT_EQ(mesh.triangleCount(), size_t(n)) << c.name;
            ASSERT_EQ(mesh.indices.size() % 3, 0u);
            for (uint32_t i : mesh.indices) ASSERT_LT(i, mesh.positions.size()) << c.name;
        }
        EXPECT_EQ(tessellateSphere(kSphereCentre, kSphereRadius, n).triangleCount(), size_t(n));
        EXPECT_EQ(tessellateDisk(kDiskCentre, kDiskNormal, kDiskRadius, n).triangleCount(), size_t(n));
    }
    // Four triangles per segment for a capped cylinder (two side, one per cap), two for a pointed
    // cone, one for a disk; never fewer than three segments.
    EXPECT_EQ(kFrustums[0].tessellate(128).segments, 32);
    EXPECT_EQ(kFrustums[3].tessellate(128).segments, 64);
    EXPECT_EQ(kFrustums[0].tessellate(1).triangleCount(), 12u);
    EXPECT_EQ(tessellateDisk(kDiskCentre, kDiskNormal, kDiskRadius, 1).triangleCount(), 3u);
    // A budget that does not divide evenly gets the nearest count.
    EXPECT_EQ(kFrustums[0].tessellate(101).triangleCount(), 100u);
    const size_t sphere100 = tessellateSphere(kSphereCentre, kSphereRadius, 100).triangleCount();
    EXPECT_NEAR(double(sphere100), 100, 4);
}

TEST(Tessellate, VerticesLieOnTheTrueSurface) {
    for (int n : kBudgets) {
        for (const FrustumCase& c : kFrustums) {
            const Tessellation mesh = c.tessellate(n);
            const double tol = roundingTolerance(mesh), h = c.height() / 2;
            for (const Vec3& p : mesh.positions) {
                double z, rho, radius;
                c.local(Vec3d(p), z, rho, radius);
                // On the side (a rim vertex or an apex), or a cap centre.
                const bool onSide = std::abs(rho - radius) <= tol && std::abs(z) <= h + tol;
                const bool capCentre = c.caps && rho <= tol && std::abs(std::abs(z) - h) <= tol;
                EXPECT_TRUE(onSide || capCentre) << c.name << " n " << n << ": z " << z << " rho " << rho;
            }
        }
        const Tessellation sphere = tessellateSphere(kSphereCentre, kSphereRadius, n);
        const double tolSphere = roundingTolerance(sphere);
        for (const Vec3& p : sphere.positions)
            EXPECT_NEAR(length(Vec3d(p) - Vec3d(kSphereCentre)), kSphereRadius, tolSphere);

        const Tessellation disk = tessellateDisk(kDiskCentre, kDiskNormal, kDiskRadius, n);
        const double tolDisk = roundingTolerance(disk);
        const Vec3d normal = normalize(Vec3d(kDiskNormal));
        for (const Vec3& p : disk.positions) {
            const Vec3d f = Vec3d(p) - Vec3d(kDiskCentre);
            const double rho = length(f - normal * dot(f, normal));
            EXPECT_NEAR(dot(f, normal), 0, tolDisk);
            EXPECT_TRUE(rho <= tolDisk || std::abs(rho - kDiskRadius) <= tolDisk) << rho;
        }
    }
}

TEST(Tessellate, FacesPointOutwardAndVolumesConverge) {
    // The meshes are inscribed in convex solids, so every face's plane has the solid's centre
    // strictly behind it when the face is wound outward.
    auto expectOutward = [](const Tessellation& mesh, const Vec3d& interior, const char* name) {
        for (size_t t = 0; t < mesh.triangleCount(); ++t) {
            const Vec3d n = faceNormal(mesh, t);
            ASSERT_GT(length(n), 0) << name << " triangle " << t << " is degenerate";
            EXPECT_GT(dot(n, vertex(mesh, t, 0) - interior), 0) << name << " triangle " << t;
        }
    };
    for (const FrustumCase& c : kFrustums) {
        if (!c.caps) continue;
        double previousError = INFINITY;
        for (int n : kBudgets) {
            const Tessellation mesh = c.tessellate(n);
            expectOutward(mesh, c.centre(), c.name);
            // An inscribed regular k-gon has k·sin(2π/k)/2π of the circle's area at every height.
            const double k = mesh.segments, ratio = k * std::sin(2 * M_PI / k) / (2 * M_PI);
            const double volume = signedVolume(mesh, c.centre());
            EXPECT_NEAR(volume / (ratio * c.volume()), 1, 1e-5) << c.name << " n " << n;
            const double error = 1 - volume / c.volume();
            EXPECT_LT(error, previousError) << c.name << " n " << n;
            previousError = error;
        }
        EXPECT_LT(previousError, 1e-4) << c.name;
    }
    double previousError = INFINITY;
    const double ball = 4 * M_PI / 3 * std::pow(double(kSphereRadius), 3);
    for (int n : kBudgets) {
        const Tessellation mesh = tessellateSphere(kSphereCentre, kSphereRadius, n);
        expectOutward(mesh, Vec3d(kSphereCentre), "sphere");
        // Between the ball it is inscribed in and the ball of radius r - maxError inside it.
        const double ratio = signedVolume(mesh, Vec3d(kSphereCentre)) / ball;
        EXPECT_LE(ratio, 1 + 1e-6);
        EXPECT_GE(ratio, std::pow(1 - mesh.maxError / kSphereRadius, 3) - 1e-6);
        EXPECT_LT(1 - ratio, previousError) << "n " << n;
        previousError = 1 - ratio;
    }
    const Tessellation disk = tessellateDisk(kDiskCentre, kDiskNormal, kDiskRadius, 64);
    for (size_t t = 0; t < disk.triangleCount(); ++t) EXPECT_GT(dot(faceNormal(disk, t), Vec3d(kDiskNormal)), 0);
}

TEST(Tessellate, CappedMeshesAreClosed) {
    for (int n : kBudgets) {
        for (const FrustumCase& c : kFrustums) {
            const Tessellation mesh = c.tessellate(n);
            const EdgeCensus e = edgeCensus(mesh);
            EXPECT_EQ(e.repeated, 0) << c.name;
            // Every edge of a closed mesh is shared; an open tube's boundary is its two rims.
            EXPECT_EQ(e.boundary, c.caps ? 0 : 2 * mesh.segments) << c.name << " n " << n;
            EXPECT_EQ(e.shared, 3 * int(mesh.triangleCount()) - e.boundary) << c.name;
        }
        const EdgeCensus sphere = edgeCensus(tessellateSphere(kSphereCentre, kSphereRadius, n));
        EXPECT_EQ(sphere.repeated + sphere.boundary, 0);
        const Tessellation disk = tessellateDisk(kDiskCentre, kDiskNormal, kDiskRadius, n);
        const EdgeCensus diskEdges = edgeCensus(disk);
        EXPECT_EQ(diskEdges.repeated, 0);
        EXPECT_EQ(diskEdges.boundary, disk.segments);
    }
}

TEST(Tessellate, ChordErrorFormula) {
    EXPECT_NEAR(circleChordError(1, 4), 1 - std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(circleChordError(2, 6), 2 - std::sqrt(3.0), 1e-15);
    EXPECT_NEAR(circleChordError(3, 2), 3, 1e-15);
    // No cancellation for fine tessellations: (π/k)²/2·r to leading order.
    EXPECT_NEAR(circleChordError(1, 100000) / (0.5 * std::pow(M_PI / 100000, 2)), 1, 1e-9);
    // An octahedron (4 segments, 2 bands): its faces are 1/sqrt(3) from the centre.
    EXPECT_NEAR(sphereGridError(1, 4, 2), 1 - 1 / std::sqrt(3.0), 1e-15);
}

TEST(Tessellate, MaxErrorIsTheLargestMeasuredRadialGap) {
    for (const FrustumCase& c : kFrustums) {
        double previous = 0;
        for (int n : kBudgets) {
            const Tessellation mesh = c.tessellate(n);
            EXPECT_DOUBLE_EQ(mesh.maxError, circleChordError(c.maxRadius(), mesh.segments));
            const double tol = roundingTolerance(mesh), h = c.height() / 2;
            // Side triangles: the radial gap r(z) − ρ, largest at the midpoints of the widest rim's
            // chords. Cap triangles (all corners on one cap plane) lie in that plane.
            double worstSide = 0;
            forTrianglePoints(mesh, [&](size_t t, const Vec3d& p) {
                double z0, z1, z2, rho, radius;
                c.local(vertex(mesh, t, 0), z0, rho, radius);
                c.local(vertex(mesh, t, 1), z1, rho, radius);
                c.local(vertex(mesh, t, 2), z2, rho, radius);
                double z;
                c.local(p, z, rho, radius);
                if (std::abs(z0 - z1) <= tol && std::abs(z1 - z2) <= tol) {
                    EXPECT_NEAR(std::abs(z), h, tol) << c.name;
                    EXPECT_LE(rho, std::max(c.baseRadius, c.topRadius) + tol) << c.name;
                } else {
                    worstSide = std::max(worstSide, radius - rho);
                }
            });
            EXPECT_LE(worstSide, mesh.maxError + tol) << c.name << " n " << n;
            EXPECT_GE(worstSide, mesh.maxError - tol) << c.name << " n " << n;
            // k grows as n, so the error falls as 1/n²: 16× per step of 4×.
            if (n != kBudgets[0]) {
                EXPECT_NEAR(previous / mesh.maxError, 16, 0.5) << c.name;
            }
            previous = mesh.maxError;
        }
    }
    for (int n : kBudgets) {
        const Tessellation sphere = tessellateSphere(kSphereCentre, kSphereRadius, n);
        const double tol = roundingTolerance(sphere);
        double worst = 0;
        forTrianglePoints(sphere, [&](size_t, const Vec3d& p) {
            worst = std::max(worst, kSphereRadius - length(p - Vec3d(kSphereCentre)));
        });
        // The largest gap of a near-equator face is at its circumcentre, between grid points:
        // the 1/12 grid finds it to within a few % (the gap is quadratic about its maximum).
        EXPECT_LE(worst, sphere.maxError + tol) << "n " << n;
        EXPECT_GE(worst, 0.97 * sphere.maxError) << "n " << n;

        const Tessellation disk = tessellateDisk(kDiskCentre, kDiskNormal, kDiskRadius, n);
        const Vec3d normal = normalize(Vec3d(kDiskNormal));
        double worstRim = 0;
        auto rho = [&](const Vec3d& p) {
            const Vec3d f = p - Vec3d(kDiskCentre);
            return length(f - normal * dot(f, normal));
        };
        for (size_t t = 0; t < disk.triangleCount(); ++t)
            for (int e = 0; e < 3; ++e) {
                const Vec3d a = vertex(disk, t, e), b = vertex(disk, t, (e + 1) % 3);
                if (rho(a) > kDiskRadius / 2 && rho(b) > kDiskRadius / 2)  // a rim chord
                    worstRim = std::max(worstRim, kDiskRadius - rho((a + b) * 0.5));
            }
        EXPECT_NEAR(worstRim, disk.maxError, roundingTolerance(disk));
    }
}

}  // namespace
}  // namespace penumbra
