#include "geometry/tessellate.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "geometry/shape_frame.h"

namespace penumbra {

namespace {

// Every shape is built from circles of latitude about a local axis: local (ρ cos φ, ρ sin φ, z)
// with φ counter-clockwise about +z from frame.s, computed in double and rounded once to float.
// A circle of radius 0 is one vertex (an apex or a pole).
struct Ring {
    uint32_t first = 0;
    int segments = 1;  // 1 for a single vertex
    uint32_t at(int i) const { return first + uint32_t(i % segments); }
    bool isPoint() const { return segments == 1; }
};

// Appends to `mesh`, whose `segments` must be set, in the local frame `local`.
class Builder {
  public:
    Builder(Tessellation& mesh, const ShapeFrame& local) : mesh_(mesh), local_(local), k_(mesh.segments) {}

    Ring ring(double z, double radius) {
        Ring r{uint32_t(mesh_.positions.size()), radius > 0 ? k_ : 1};
        for (int i = 0; i < r.segments; ++i) {
            const double phi = 2 * M_PI * i / k_;
            vertex({radius * std::cos(phi), radius * std::sin(phi), z});
        }
        return r;
    }
    uint32_t vertex(const Vec3d& pLocal) {
        mesh_.positions.push_back(Vec3(local_.pointToWorld(pLocal)));
        return uint32_t(mesh_.positions.size() - 1);
    }

    // The band between two rings, `upper` further along +z: a quad per segment, or a triangle
    // where one ring is a point. Outward is away from the axis.
    void band(const Ring& lower, const Ring& upper) {
        for (int i = 0; i < k_; ++i) {
            if (!lower.isPoint()) triangle(lower.at(i), lower.at(i + 1), upper.at(i + 1));
            if (!upper.isPoint()) triangle(lower.at(i), upper.at(i + 1), upper.at(i));
        }
    }
    // A fan from `centre` to a ring in the plane z = const; facing +z or -z.
    void fan(uint32_t centre, const Ring& rim, bool facesUp) {
        for (int i = 0; i < k_; ++i) {
            if (facesUp)
                triangle(centre, rim.at(i), rim.at(i + 1));
            else
                triangle(centre, rim.at(i + 1), rim.at(i));
        }
    }

  private:
    void triangle(uint32_t a, uint32_t b, uint32_t c) { mesh_.indices.insert(mesh_.indices.end(), {a, b, c}); }

    Tessellation& mesh_;
    const ShapeFrame& local_;
    int k_;
};

int segmentsFor(int triangles, int perSegment) {
    return std::max(3, int(std::lround(double(triangles) / perSegment)));
}

// The point at polar angle θ from -y and azimuth φ on the unit sphere, in Sphere's axes.
Vec3d unitSpherePoint(double theta, double phi) {
    return {std::sin(theta) * std::sin(phi), -std::cos(theta), std::sin(theta) * std::cos(phi)};
}

// Distance from the origin to a triangle whose vertices lie on the unit sphere. The foot of the
// perpendicular from the origin is the triangle's circumcentre c; if c is outside, the closest
// point is on an edge, and on each chord the point closest to c (and so to the origin) is its
// midpoint, the foot of the perpendicular bisector through c.
double unitSphereTriangleDistance(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
    const Vec3d n = cross(b - a, c - a);
    const double area2 = length(n);
    if (area2 == 0) return std::numeric_limits<double>::infinity();  // a pole's degenerate half of its quad
    const Vec3d nHat = n / area2;
    const Vec3d foot = nHat * dot(nHat, a);
    const bool inside = dot(cross(b - a, foot - a), n) >= 0 && dot(cross(c - b, foot - b), n) >= 0 &&
                        dot(cross(a - c, foot - c), n) >= 0;
    if (inside) return std::abs(dot(nHat, a));
    return std::min({length((a + b) * 0.5), length((b + c) * 0.5), length((c + a) * 0.5)});
}

}  // namespace

double circleChordError(double radius, int segments) {
    // 1 - cos x = 2 sin²(x/2), without the cancellation for large k.
    const double s = std::sin(M_PI / (2 * segments));
    return radius * 2 * s * s;
}

double sphereGridError(double radius, int segments, int bands) {
    // The grid is symmetric under rotation by one segment, so one sector's quads tell all.
    const double alpha = 2 * M_PI / segments;
    double closest = std::numeric_limits<double>::infinity();
    for (int j = 0; j < bands; ++j) {
        const double lo = M_PI * j / bands, hi = M_PI * (j + 1) / bands;
        const Vec3d a = unitSpherePoint(lo, 0), b = unitSpherePoint(lo, alpha);
        const Vec3d c = unitSpherePoint(hi, alpha), d = unitSpherePoint(hi, 0);
        closest = std::min({closest, unitSphereTriangleDistance(a, b, c), unitSphereTriangleDistance(a, c, d)});
    }
    return radius * (1 - closest);
}

Tessellation tessellateCone(const Vec3& base, const Vec3& top, float baseRadius, float topRadius, bool caps,
                            int triangles) {
    const Vec3d b(base), t(top);
    const ShapeFrame local = ShapeFrame::make((b + t) * 0.5, t - b);
    const double halfHeight = 0.5 * length(t - b);
    const bool baseRing = baseRadius > 0, topRing = topRadius > 0;
    const int perSegment = (baseRing && topRing ? 2 : 1) + (caps ? int(baseRing) + int(topRing) : 0);

    Tessellation mesh;
    mesh.segments = segmentsFor(triangles, perSegment);
    Builder build(mesh, local);
    mesh.maxError = circleChordError(std::max(baseRadius, topRadius), mesh.segments);
    const Ring lower = build.ring(-halfHeight, baseRadius), upper = build.ring(halfHeight, topRadius);
    build.band(lower, upper);
    if (caps && baseRing) build.fan(build.vertex({0, 0, -halfHeight}), lower, false);
    if (caps && topRing) build.fan(build.vertex({0, 0, halfHeight}), upper, true);
    return mesh;
}

Tessellation tessellateCylinder(const Vec3& base, const Vec3& top, float radius, bool caps, int triangles) {
    return tessellateCone(base, top, radius, radius, caps, triangles);
}

Tessellation tessellateSphere(const Vec3& centre, float radius, int triangles) {
    // 2·k·(bands - 1) triangles. Among the grids closest to the budget, the most accurate: for
    // 2048, 64 segments × 17 bands (maxError 0.0055 r) rather than 32 × 33 (0.0059 r).
    int bestK = 3, bestBands = 2;
    long bestMiss = std::numeric_limits<long>::max();
    double bestError = std::numeric_limits<double>::infinity();
    for (int bands = 2; 6 * (bands - 1) <= std::max(triangles, 6); ++bands) {
        const int k = segmentsFor(triangles, 2 * (bands - 1));
        const long miss = std::labs(2L * k * (bands - 1) - triangles);
        const double error = sphereGridError(1, k, bands);
        if (miss < bestMiss || (miss == bestMiss && error < bestError)) {
            bestK = k;
            bestBands = bands;
            bestMiss = miss;
            bestError = error;
        }
    }

    // Sphere's axes as a frame about +y with φ = 0 at +z (sphere.h): s = +z, t = +x, n = +y.
    const ShapeFrame local{Vec3d(centre), {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}};
    Tessellation mesh;
    mesh.segments = bestK;
    mesh.bands = bestBands;
    Builder build(mesh, local);
    mesh.maxError = sphereGridError(radius, bestK, bestBands);
    Ring lower = build.ring(-double(radius), 0);
    for (int j = 1; j <= bestBands; ++j) {
        const double theta = M_PI * j / bestBands;
        // sin(π) is 1.2e-16, not 0: the north pole is set to a point explicitly.
        const Ring upper = build.ring(-radius * std::cos(theta), j == bestBands ? 0 : radius * std::sin(theta));
        build.band(lower, upper);
        lower = upper;
    }
    return mesh;
}

Tessellation tessellateDisk(const Vec3& centre, const Vec3& normal, float radius, int triangles) {
    const ShapeFrame local = ShapeFrame::make(Vec3d(centre), Vec3d(normal));
    Tessellation mesh;
    mesh.segments = segmentsFor(triangles, 1);
    Builder build(mesh, local);
    mesh.maxError = circleChordError(radius, mesh.segments);
    const uint32_t centreVertex = build.vertex({0, 0, 0});
    build.fan(centreVertex, build.ring(0, radius), true);
    return mesh;
}

}  // namespace penumbra
