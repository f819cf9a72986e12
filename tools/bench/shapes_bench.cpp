// Cost of the analytic shapes (Embree user geometry, accel/analytic_adapter.h), expanded and
// compact (geometry/analytic_shapes.h), against the same
// shapes tessellated (geometry/tessellate.h) into native Embree triangles: ns per ray through
// Accel::intersect and Accel::occluded, and Embree's bytes per shape, BVH included.
//
// Each scene holds kShapes cones, cylinders or spheres of size ~1, placed at random (seeded) in a
// box 80 units wide, so a ray traverses a real BVH and meets few shapes; the tessellated scenes
// hold all of them in one TriangleMesh. Rays are made up front (kRays per pool, no allocation in
// the timed loop), each aimed from 2-4 sizes away at a random point of the cube around a random
// shape (half-width: half its length plus its largest radius): "hit" rays at points inside the
// shape, "miss" rays at points outside it, kept only if the analytic scene agrees that they hit
// something / nothing, so a miss pays for traversal, box tests and the shape's own rejection.
// The tessellated scenes trace the same rays.
//
// Counters: ns_per_ray; silhouette_error, the tessellation's maxError relative to the shape's
// largest radius (0 for the analytic shape); bytes_per_shape, (Accel::embreeBytes() + the
// geometry's own records) / kShapes;
// triangles, per shape. Single-threaded (one benchmark thread; Embree's build threads are not
// timed).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "accel/accel.h"
#include "geometry/analytic_shapes.h"
#include "geometry/cone.h"
#include "geometry/cylinder.h"
#include "geometry/sphere.h"
#include "geometry/tessellate.h"
#include "geometry/triangle_mesh.h"
#include "math/hash.h"
#include "scene/render_scene.h"

namespace penumbra {
namespace {

constexpr int kShapes = 1000;
constexpr int kRays = 4096;
constexpr float kBox = 80;
const int kTessellations[] = {32, 128, 512, 2048};

enum class Kind { Cone, Cylinder, Sphere };
const char* kindName(Kind k) { return k == Kind::Cone ? "cone" : (k == Kind::Cylinder ? "cylinder" : "sphere"); }

struct Random {
    SampleStream stream;
    float uniform(float lo, float hi) { return lo + (hi - lo) * stream.next(); }
    Vec3 direction() {
        const float z = uniform(-1, 1), phi = uniform(0, 2 * float(M_PI)), s = std::sqrt(1 - z * z);
        return {s * std::cos(phi), s * std::sin(phi), z};
    }
};

// One shape's parameters, as given to make() and to tessellate*().
struct ShapeSpec {
    Vec3 base, top;  // sphere: base is the centre
    float baseRadius, topRadius;

    Vec3 centre() const { return (base + top) * 0.5f; }
    float maxRadius() const { return std::max(baseRadius, topRadius); }
};

std::vector<ShapeSpec> randomShapes(Kind kind) {
    Random rng{SampleStream(hashWords(0x5ba7e5, uint64_t(kind)))};
    std::vector<ShapeSpec> specs;
    for (int i = 0; i < kShapes; ++i) {
        const Vec3 c{rng.uniform(0, kBox), rng.uniform(0, kBox), rng.uniform(0, kBox)};
        const Vec3 halfAxis = rng.direction() * rng.uniform(0.5f, 1);
        const float r = rng.uniform(0.3f, 0.8f);
        switch (kind) {
            case Kind::Cone: specs.push_back({c - halfAxis, c + halfAxis, r, r * rng.uniform(0.1f, 0.7f)}); break;
            case Kind::Cylinder: specs.push_back({c - halfAxis, c + halfAxis, r, r}); break;
            case Kind::Sphere: specs.push_back({c, c, r, r}); break;
        }
    }
    return specs;
}

RenderScene analyticScene(Kind kind, const std::vector<ShapeSpec>& specs, ShapeStorage storage = ShapeStorage::Expanded) {
    RenderScene scene;
    auto cones = std::make_unique<AnalyticShapes<Cone>>();
    auto cylinders = std::make_unique<AnalyticShapes<Cylinder>>();
    auto spheres = std::make_unique<AnalyticShapes<Sphere>>();
    for (uint32_t i = 0; i < specs.size(); ++i) {
        const ShapeSpec& s = specs[i];
        switch (kind) {
            case Kind::Cone: cones->add({s.base, s.top, s.baseRadius, s.topRadius, true}, 0, uint32_t(i)); break;
            case Kind::Cylinder: cylinders->add({s.base, s.top, s.baseRadius, true}, 0, uint32_t(i)); break;
            case Kind::Sphere: spheres->add({s.base, s.baseRadius}, 0, uint32_t(i)); break;
        }
    }
    cones->prepare(storage);
    cylinders->prepare(storage);
    spheres->prepare(storage);
    scene.geometries.push_back(std::move(cones));
    scene.geometries.push_back(std::move(cylinders));
    scene.geometries.push_back(std::move(spheres));
    return scene;
}

Tessellation tessellate(Kind kind, const ShapeSpec& s, int triangles) {
    switch (kind) {
        case Kind::Cone: return tessellateCone(s.base, s.top, s.baseRadius, s.topRadius, true, triangles);
        case Kind::Cylinder: return tessellateCylinder(s.base, s.top, s.baseRadius, true, triangles);
        case Kind::Sphere: break;
    }
    return tessellateSphere(s.base, s.baseRadius, triangles);
}

// All shapes in one mesh; `relativeError` gets the largest maxError / radius among them.
RenderScene tessellatedScene(Kind kind, const std::vector<ShapeSpec>& specs, int triangles, double& relativeError) {
    RenderScene scene;
    auto mesh = std::make_unique<TriangleMesh>();
    std::vector<Vec3>& positions = mesh->positions.owned();
    relativeError = 0;
    for (const ShapeSpec& s : specs) {
        const Tessellation t = tessellate(kind, s, triangles);
        const uint32_t first = uint32_t(positions.size());
        positions.insert(positions.end(), t.positions.begin(), t.positions.end());
        for (uint32_t i : t.indices) mesh->indices.push_back(first + i);
        relativeError = std::max(relativeError, t.maxError / s.maxRadius());
    }
    scene.geometries.push_back(std::move(mesh));
    return scene;
}

// Exact point-in-solid for the ray generator (the cone's radius is linear along its axis).
bool inside(Kind kind, const ShapeSpec& s, const Vec3& p) {
    if (kind == Kind::Sphere) return length(p - s.base) <= s.baseRadius;
    const Vec3 axis = s.top - s.base;
    const float along = dot(p - s.base, axis) / dot(axis, axis);
    if (along < 0 || along > 1) return false;
    return length(p - (s.base + axis * along)) <= s.baseRadius + (s.topRadius - s.baseRadius) * along;
}

struct RayPools {
    std::vector<Ray> hit, miss;
};

RayPools makeRays(Kind kind, const std::vector<ShapeSpec>& specs, const Accel& analytic) {
    Random rng{SampleStream(hashWords(0x7a75, uint64_t(kind)))};
    RayPools pools;
    while (pools.hit.size() < kRays || pools.miss.size() < kRays) {
        const ShapeSpec& s = specs[size_t(rng.uniform(0, 1) * kShapes) % kShapes];
        const float size = length(s.top - s.base) * 0.5f + s.maxRadius();
        // A point of the shape's bounding cube; inside the solid for a hit ray, outside for a miss.
        const Vec3 target = s.centre() + Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)} * size;
        const bool aimedIn = inside(kind, s, target);
        std::vector<Ray>& pool = aimedIn ? pools.hit : pools.miss;
        if (pool.size() >= kRays) continue;
        Ray ray;
        ray.o = target - rng.direction() * (size * rng.uniform(2, 4));
        ray.d = normalize(target - ray.o);
        HitRecord h;
        if (analytic.intersect(ray, h) == aimedIn) pool.push_back(ray);
    }
    return pools;
}

// The shapes and rays of one kind, and one scene of them at a time (a 2048-triangle scene holds
// 2M triangles). Benchmarks of a scene are registered together, so each scene is built once.
struct Field {
    Kind kind;
    std::vector<ShapeSpec> specs;
    RayPools rays;
};
const Field& field(Kind kind) {
    static std::unique_ptr<Field> current;
    if (!current || current->kind != kind) {
        current.reset(new Field{kind, randomShapes(kind), {}});
        const RenderScene scene = analyticScene(kind, current->specs);
        current->rays = makeRays(kind, current->specs, Accel(scene.geometries));
    }
    return *current;
}

struct Bench {
    Kind kind = Kind::Cone;
    int triangles = 0;  // 0: the analytic shapes
    double relativeError = 0;
    RenderScene scene;
    std::unique_ptr<Accel> accel;  // refers to `scene`
};
const Bench& bench(Kind kind, int triangles) {
    static std::unique_ptr<Bench> current;
    if (!current || current->kind != kind || current->triangles != triangles) {
        const Field& f = field(kind);
        current.reset();  // release the previous BVH first
        current = std::make_unique<Bench>();
        current->kind = kind;
        current->triangles = triangles;
        current->scene = triangles <= 0 ? analyticScene(kind, f.specs, triangles == 0 ? ShapeStorage::Expanded : ShapeStorage::Compact)
                                        : tessellatedScene(kind, f.specs, triangles, current->relativeError);
        current->accel = std::make_unique<Accel>(current->scene.geometries);
    }
    return *current;
}

void traceRays(benchmark::State& state, Kind kind, int triangles, bool occlusion, bool hits) {
    const Bench& b = bench(kind, triangles);
    const RayPools& pools = field(kind).rays;
    const std::vector<Ray>& rays = hits ? pools.hit : pools.miss;
    for (auto _ : state) {
        for (const Ray& ray : rays) {
            if (occlusion) {
                benchmark::DoNotOptimize(b.accel->occluded(ray));
            } else {
                HitRecord h;
                benchmark::DoNotOptimize(b.accel->intersect(ray, h));
                benchmark::DoNotOptimize(h);
            }
        }
    }
    // kInvert of a rate: seconds per (rays × 1e-9), i.e. ns per ray.
    state.counters["ns_per_ray"] = benchmark::Counter(double(rays.size()) * 1e-9,
                                                      benchmark::Counter::kIsIterationInvariantRate |
                                                          benchmark::Counter::kInvert);
    state.counters["silhouette_error"] = b.relativeError;
    size_t recordBytes = 0;
    for (const auto& g : b.scene.geometries) recordBytes += g->recordBytes();
    state.counters["bytes_per_shape"] = double(b.accel->embreeBytes() + recordBytes) / kShapes;
    state.counters["triangles"] = std::max(triangles, 0);
}

// Names: <query>/<shape>/<hit|miss>/<analytic|compact|tri:N>, grouped by scene ("analytic" keeps
// the shapes expanded, "compact" as the scene gave them: ShapeStorage).
const bool kRegistered = [] {
    for (Kind kind : {Kind::Cone, Kind::Cylinder, Kind::Sphere}) {
        std::vector<int> variants = {0, -1};
        variants.insert(variants.end(), std::begin(kTessellations), std::end(kTessellations));
        for (int triangles : variants)
            for (bool occlusion : {false, true})
                for (bool hits : {true, false}) {
                    const std::string name = std::string(occlusion ? "occluded/" : "intersect/") + kindName(kind) +
                                             (hits ? "/hit/" : "/miss/") +
                                             (triangles > 0 ? "tri:" + std::to_string(triangles)
                                                            : std::string(triangles == 0 ? "analytic" : "compact"));
                    benchmark::RegisterBenchmark(name.c_str(), traceRays, kind, triangles, occlusion, hits);
                }
    }
    return true;
}();

}  // namespace
}  // namespace penumbra

BENCHMARK_MAIN();
