// Secondary rays leaving native planar primitives never hit the surface they leave
// (HARD_CASES.md case 10 for triangles and quads), near the origin and 1e5 away; the quad
// light has no holes along its diagonal or edges and never shadows its own sample points
// (case 26).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "accel/accel.h"
#include "geometry/quad_set.h"
#include "geometry/triangle_mesh.h"
#include "math/hash.h"
#include "support/render_text.h"

namespace penumbra {
namespace {

Vec3 randomVec(SampleStream& rng) { return {rng.next() * 2 - 1, rng.next() * 2 - 1, rng.next() * 2 - 1}; }

Vec3 randomDirection(SampleStream& rng) {
    for (;;) {
        const Vec3 v = randomVec(rng);
        if (lengthSquared(v) > 1e-4f && lengthSquared(v) <= 1) return normalize(v);
    }
}

// A ray arrives at point (u, v) of primitive `prim` (of the scene's only geometry) from the side
// of w; the ray spawned from that hit toward w must not meet the same primitive again.
bool spawnedRayHitsItself(const Accel& accel, uint32_t prim, float u, float v, const Vec3& w) {
    HitRecord record;
    record.geomID = 0;
    record.primID = prim;
    record.u = u;
    record.v = v;
    Ray incoming;
    incoming.d = -w;
    const SurfaceHit hit = accel.surfaceHit(incoming, record);
    HitRecord again;
    return accel.intersect(hit.spawnRay(w), again) && again.primID == prim;
}

// Random triangles of sizes 1e-3 … 10 scattered within `spread` of the origin; from random
// points on each, rays to random directions on either side; counts hits on the same triangle.
TEST(SelfIntersection, TrianglesNeverHitThemselves) {
    for (float spread : {0.0f, 1.0f, 1e3f, 1e5f}) {
        SampleStream rng(hashWords(17, uint64_t(spread)));
        RenderScene scene;
        auto mesh = std::make_unique<TriangleMesh>();
        const int triangles = 1000;
        for (int t = 0; t < triangles; ++t) {
            const Vec3 centre = randomVec(rng) * spread;
            const float size = 1e-3f + rng.next() * 10;
            for (int v = 0; v < 3; ++v) {
                mesh->positions.owned().push_back(centre + randomVec(rng) * size);
                mesh->indices.push_back(uint32_t(3 * t + v));
            }
        }
        scene.geometries.push_back(std::move(mesh));
        const Accel accel(scene.geometries);
        int selfHits = 0, rays = 0;
        for (int t = 0; t < triangles; ++t)
            for (int i = 0; i < 200; ++i) {
                float u = rng.next(), v = rng.next();
                if (u + v > 1) {
                    u = 1 - u;
                    v = 1 - v;
                }
                const Vec3 w = randomDirection(rng);
                selfHits += spawnedRayHitsItself(accel, uint32_t(t), u, v, w);
                ++rays;
            }
        EXPECT_EQ(selfHits, 0) << "spread " << spread << ": " << selfHits << " of " << rays;
    }
}

TEST(SelfIntersection, QuadsNeverHitThemselves) {
    for (float spread : {0.0f, 1e5f}) {
        SampleStream rng(hashWords(23, uint64_t(spread)));
        RenderScene scene;
        auto quads = std::make_unique<QuadSet>(false);
        for (int q = 0; q < 500; ++q) quads->add({randomVec(rng) * spread, randomVec(rng) * 5.0f, randomVec(rng) * 5.0f}, 0);
        scene.geometries.push_back(std::move(quads));
        const Accel accel(scene.geometries);
        int selfHits = 0;
        for (int q = 0; q < 500; ++q)
            for (int i = 0; i < 400; ++i) {
                const Vec3 w = randomDirection(rng);
                const float u = rng.next(), v = rng.next();
                selfHits += spawnedRayHitsItself(accel, uint32_t(q), u, v, w);
            }
        EXPECT_EQ(selfHits, 0) << "spread " << spread;
    }
}

// Flat tessellated planes: a grid of 16×16 cells, two triangles each, sharing vertices and edges,
// in a plane through an exact lattice, so every vertex is an exact float and the plane is flat,
// float for float (normals with small integer components, cells of 2^-10 … 2^3 in-plane
// lattice steps, at the origin and 2^10 and 2^16 away on each axis). From points on it, a third
// of them within a few ulps of an edge, rays to random directions on either side must not meet
// the plane again: neither the triangle they leave nor a neighbour across an edge, which a float
// test of that neighbour can find when the origin is within its rounding of the plane.
TEST(SelfIntersection, TessellatedPlanesNeverHitThemselves) {
    const Vec3d normals[] = {{0, 1, 0}, {1, 2, 3}, {3, -1, 2}, {1, 1, 1}, {4, -3, 1}, {0, 1, 7}, {5, 2, -1}, {2, -7, 3}};
    int planes = 0, totalSelfHits = 0;
    for (int e : {0, 10, 16})
        for (int scaleExponent : {-10, -3, 3})
            for (const Vec3d& n : normals) {
                const double o = e == 0 ? 0.0 : std::ldexp(1.0, e);
                const Vec3d offset(o, -o, o);
                // In-plane lattice vectors with integer components: n × axis and n × (n × axis).
                const Vec3d axis = std::abs(n.x) < std::abs(n.y) ? Vec3d(1, 0, 0) : Vec3d(0, 1, 0);
                const Vec3d e1 = cross(n, axis), e2 = cross(n, e1);
                const double scale = std::ldexp(1.0, scaleExponent);
                const int cells = 16;
                auto mesh = std::make_unique<TriangleMesh>();
                bool exact = true;
                for (int i = 0; i <= cells; ++i)
                    for (int j = 0; j <= cells; ++j) {
                        const Vec3d p = offset + (e1 * double(i - cells / 2) + e2 * double(j - cells / 2)) * scale;
                        exact = exact && Vec3d(Vec3(p)) == p;
                        mesh->positions.owned().push_back(Vec3(p));
                    }
                if (!exact) continue;  // not flat in float at this offset and scale
                ++planes;
                for (int i = 0; i < cells; ++i)
                    for (int j = 0; j < cells; ++j) {
                        const uint32_t a = uint32_t(i * (cells + 1) + j), b = a + 1, c = a + uint32_t(cells + 1), d = c + 1;
                        for (uint32_t v : {a, b, d, a, d, c}) mesh->indices.push_back(v);
                    }
                const uint32_t triangles = uint32_t(mesh->triangleCount());
                RenderScene scene;
                scene.geometries.push_back(std::move(mesh));
                const Accel accel(scene.geometries);
                SampleStream rng(hashWords(29, uint64_t(e), uint64_t(scaleExponent + 100), uint64_t(planes)));
                int selfHits = 0;
                const int rays = 20000;
                for (int r = 0; r < rays; ++r) {
                    const uint32_t prim = std::min(uint32_t(rng.next() * float(triangles)), triangles - 1);
                    float u = rng.next(), v = rng.next();
                    if (u + v > 1) {
                        u = 1 - u;
                        v = 1 - v;
                    }
                    // A third on an edge (u = 0, v = 0 or u + v = 1), up to 3 ulps inside.
                    const float nudge = float(int(rng.next() * 4)) * 6e-8f;
                    switch (r % 9) {
                        case 0: u = nudge; break;
                        case 1: v = nudge; break;
                        case 2: v = std::max(0.0f, 1 - u - nudge); break;
                        default: break;
                    }
                    HitRecord record;
                    record.geomID = 0;
                    record.primID = prim;
                    record.u = u;
                    record.v = v;
                    const Vec3 w = randomDirection(rng);
                    Ray incoming;
                    incoming.d = -w;
                    const SurfaceHit hit = accel.surfaceHit(incoming, record);
                    HitRecord again;
                    selfHits += accel.intersect(hit.spawnRay(w), again);
                }
                totalSelfHits += selfHits;
                EXPECT_EQ(selfHits, 0) << "normal (" << n.x << ", " << n.y << ", " << n.z << "), offset 2^" << e
                                       << ", lattice step 2^" << scaleExponent << ": " << selfHits << " of " << rays
                                       << " rays met the plane again";
            }
    EXPECT_GE(planes, 50);
    std::printf("%d planes, %d rays, %d met their plane again\n", planes, planes * 20000, totalSelfHits);
}

const char* kLightScene = R"({
  "lights": [{"type": "quad", "corner": [-1, 2, -1], "edge_u": [2, 0, 0], "edge_v": [0, 0, 2], "radiance": 1}],
  "objects": [{"type": "quad", "corner": [-5, 0, -5], "edge_u": [0, 0, 10], "edge_v": [10, 0, 0]}]})";

TEST(LightQuad, NoHolesOnDiagonalOrEdges) {
    const LoadedScene s = loadSceneFromText(kLightScene, "light.json", ".");
    const Accel accel(s.scene.geometries);
    int misses = 0;
    // Rays from below straight up through the diagonal x = z (where Embree splits the quad)
    // and the anti-diagonal, 1-ulp sweeps included, must all hit the light.
    for (int i = 1; i < 1000; ++i) {
        const float a = -1 + 2 * float(i) / 1000;
        for (float b : {a, nextFloatUp(a), nextFloatDown(a), -a}) {
            Ray ray;
            ray.o = {a, 1, b};
            ray.d = {0, 1, 0};
            HitRecord hit;
            if (!accel.intersect(ray, hit) || accel.surfaceHit(ray, hit).light != 0) ++misses;
        }
    }
    EXPECT_EQ(misses, 0);
    // Oblique rays through points of the diagonal.
    SampleStream rng(5);
    for (int i = 0; i < 10000; ++i) {
        const float a = rng.next() * 2 - 1;
        const Vec3 target(a, 2, a);
        const Vec3 origin = target - randomDirection(rng) * 3.0f;
        if (origin.y >= 2) continue;
        Ray ray;
        ray.o = origin;
        ray.d = target - origin;
        ray.tMax = 2;
        HitRecord hit;
        if (!accel.intersect(ray, hit)) ++misses;
    }
    EXPECT_EQ(misses, 0);
}

TEST(LightQuad, NeverShadowsItsOwnSamplePoints) {
    const LoadedScene s = loadSceneFromText(kLightScene, "light.json", ".");
    const Accel accel(s.scene.geometries);
    SampleStream rng(9);
    int blocked = 0;
    for (int i = 0; i < 100000; ++i) {
        const Vec3 p(rng.next() * 8 - 4, 0, rng.next() * 8 - 4);
        const float u = rng.next(), v = rng.next();
        LightSamples samples;
        s.scene.lights[0]->sample(p, 1, &u, &v, samples);
        const LightSample ls = samples[0];
        Ray ray;
        ray.o = p + Vec3(0, 1e-3f, 0);
        ray.d = ls.pLight - ray.o;
        ray.tMax = 1;
        blocked += accel.occluded(ray);
    }
    EXPECT_EQ(blocked, 0);
}

TEST(LightQuad, RaysInItsPlaneGiveNoNaN) {
    // Either answer is acceptable for a ray in the light's plane; a hit must be a real one.
    const LoadedScene s = loadSceneFromText(kLightScene, "light.json", ".");
    const Accel accel(s.scene.geometries);
    for (float z : {-1.0f, -0.3f, 0.0f, 0.7f, 1.0f}) {
        Ray ray;
        ray.o = {-3, 2, z};
        ray.d = {1, 0, 0};
        HitRecord hit;
        if (accel.intersect(ray, hit)) {
            EXPECT_TRUE(std::isfinite(hit.t));
            EXPECT_GE(hit.t, 2.0f - 1e-5f);
            EXPECT_LE(hit.t, 4.0f + 1e-5f);
        }
    }
}

}  // namespace
}  // namespace penumbra
