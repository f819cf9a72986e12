// instancing_bench (tools/instancing_bench.sh): Penumbra's instancing — one Embree user geometry
// per InstanceSet whose primitives trace the prototype's scene in object space
// (accel/instance_adapter.h) — against Embree's native instances (one RTC_GEOMETRY_TYPE_INSTANCE
// per copy), on the same prototype, placements and rays.
//
// The prototype is a bumpy grid of 2·32² triangles in [0,1]²; N copies (--instances, default
// 10⁴ and 10⁶) sit on a √N × √N lattice, each rotated about z by a different angle and scaled by
// 0.9. Rays: --rays (default 10⁶) from random points 5 above the lattice, downward with random
// tilt, the same for both (fixed seed), traced one by one (rtcIntersect1) on one thread.
// Reported per N and method: build seconds (creating, committing and building, timed from the
// first Embree call to the scene's commit), bytes per instance as resident memory grew
// (/proc/self/statm, both methods in fresh processes of their own: the tool re-runs itself
// with --one), Mrays/s, and the hit count and Σt, which must agree to within the methods'
// different float roundings of the rays into object space.
#include <embree3/rtcore.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "accel/accel.h"
#include "geometry/instance_set.h"
#include "geometry/triangle_mesh.h"

namespace penumbra {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

size_t residentBytes() {
    std::ifstream statm("/proc/self/statm");
    size_t pages = 0, resident = 0;
    statm >> pages >> resident;
    return resident * size_t(sysconf(_SC_PAGESIZE));
}

std::unique_ptr<TriangleMesh> grid() {
    const int g = 32;
    auto mesh = std::make_unique<TriangleMesh>();
    for (int j = 0; j <= g; ++j)
        for (int i = 0; i <= g; ++i)
            mesh->positions.owned().push_back({i / float(g), j / float(g), 0.1f * std::sin(i * 0.7f) * std::cos(j * 0.9f)});
    for (int j = 0; j < g; ++j)
        for (int i = 0; i < g; ++i) {
            const uint32_t a = uint32_t(j * (g + 1) + i);
            for (uint32_t v : {a, a + 1, a + g + 1, a + 1, a + g + 2, a + g + 1}) mesh->indices.push_back(v);
        }
    return mesh;
}

std::array<float, 12> placementRows(size_t k, size_t side) {
    const float angle = 0.3f * float(k), s = 0.9f;
    const float c = std::cos(angle) * s, sn = std::sin(angle) * s;
    return {c, -sn, 0, float(k % side), sn, c, 0, float(k / side), 0, 0, s, 0};
}

struct Result {
    double buildSeconds = 0, mrays = 0, bytesPerInstance = 0, tSum = 0;
    size_t hits = 0;
};

Result trace(RTCScene scene, size_t side, size_t rayCount) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(0, 1);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    Result r;
    const auto start = Clock::now();
    for (size_t q = 0; q < rayCount; ++q) {
        RTCRayHit rh;
        rh.ray.org_x = u(rng) * float(side);
        rh.ray.org_y = u(rng) * float(side);
        rh.ray.org_z = 5;
        rh.ray.dir_x = u(rng) - 0.5f;
        rh.ray.dir_y = u(rng) - 0.5f;
        rh.ray.dir_z = -1;
        rh.ray.tnear = 0;
        rh.ray.tfar = std::numeric_limits<float>::infinity();
        rh.ray.mask = ~0u;
        rh.ray.flags = 0;
        rh.ray.time = 0;
        rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &context, &rh);
        if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
            ++r.hits;
            r.tSum += rh.ray.tfar;
        }
    }
    r.mrays = double(rayCount) / 1e6 / seconds(start, Clock::now());
    return r;
}

// Penumbra's path: an InstanceSet through Accel.
Result ours(size_t count, size_t rays) {
    const size_t side = size_t(std::ceil(std::sqrt(double(count))));
    Prototype prototype;
    prototype.geometries.push_back(grid());
    prototype.bounds = prototype.geometries[0]->bounds();
    { const Accel warmUp(GeometryList{}); }  // Embree's one-time start (threads, tables), as native's device has had
    const size_t before = residentBytes();
    const auto start = Clock::now();
    GeometryList list;
    auto set = std::make_unique<InstanceSet>(prototype);
    set->reserve(count);
    std::string problem;
    for (size_t k = 0; k < count; ++k) set->add(*Placement::fromRows(placementRows(k, side), problem), 0);  // the grid is no named object
    list.push_back(std::move(set));
    const Accel accel(list);
    Result r = trace(accel.embreeScene(), side, rays);
    r.buildSeconds = seconds(start, Clock::now()) - double(rays) / 1e6 / r.mrays;
    r.bytesPerInstance = double(residentBytes() - before) / double(count);
    return r;
}

// Embree's own instances, one geometry per copy, over the same prototype scene.
Result native(size_t count, size_t rays) {
    const size_t side = size_t(std::ceil(std::sqrt(double(count))));
    const std::unique_ptr<TriangleMesh> mesh = grid();
    RTCDevice device = rtcNewDevice(nullptr);
    RTCScene prototype = rtcNewScene(device);
    rtcSetSceneFlags(prototype, RTC_SCENE_FLAG_ROBUST);
    RTCGeometry tri = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(tri, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 12, mesh->positions.size()));
    auto* i = static_cast<unsigned*>(rtcSetNewGeometryBuffer(tri, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12, mesh->triangleCount()));
    std::copy_n(&mesh->positions[0].x, 3 * mesh->positions.size(), v);
    std::copy_n(mesh->indices.data(), mesh->indices.size(), i);
    rtcCommitGeometry(tri);
    rtcAttachGeometry(prototype, tri);
    rtcReleaseGeometry(tri);
    rtcCommitScene(prototype);
    const size_t before = residentBytes();
    const auto start = Clock::now();
    RTCScene top = rtcNewScene(device);
    rtcSetSceneFlags(top, RTC_SCENE_FLAG_ROBUST);
    for (size_t k = 0; k < count; ++k) {
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
        rtcSetGeometryInstancedScene(g, prototype);
        rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT3X4_ROW_MAJOR, placementRows(k, side).data());
        rtcCommitGeometry(g);
        rtcAttachGeometry(top, g);
        rtcReleaseGeometry(g);
    }
    rtcCommitScene(top);
    Result r;
    r.buildSeconds = seconds(start, Clock::now());
    r.bytesPerInstance = double(residentBytes() - before) / double(count);
    const Result t = trace(top, side, rays);
    r.mrays = t.mrays;
    r.hits = t.hits;
    r.tSum = t.tSum;
    rtcReleaseScene(top);
    rtcReleaseScene(prototype);
    rtcReleaseDevice(device);
    return r;
}

}  // namespace
}  // namespace penumbra

int main(int argc, char** argv) {
    using namespace penumbra;
    std::vector<size_t> counts;
    size_t rays = 1000000;
    std::string one;
    for (int a = 1; a < argc; ++a) {
        const std::string arg = argv[a];
        if (arg == "--instances" && a + 1 < argc)
            counts.push_back(std::stoull(argv[++a]));
        else if (arg == "--rays" && a + 1 < argc)
            rays = std::stoull(argv[++a]);
        else if (arg == "--one" && a + 1 < argc)
            one = argv[++a];
        else {
            std::fprintf(stderr, "usage: instancing_bench [--instances N]... [--rays N]\n");
            return 2;
        }
    }
    if (counts.empty()) counts = {10000, 1000000};
    if (!one.empty()) {  // a child run: one method, one count, printed as numbers
        const Result r = one == "ours" ? ours(counts[0], rays) : native(counts[0], rays);
        std::printf("%.6f %.1f %.4f %zu %.9g\n", r.buildSeconds, r.bytesPerInstance, r.mrays, r.hits, r.tSum);
        return 0;
    }
    std::printf("| instances | method | build s | bytes/instance | Mrays/s | hits | Σt |\n|---|---|---|---|---|---|---|\n");
    for (const size_t n : counts)
        for (const char* method : {"ours", "native"}) {
            const std::string command = std::string(argv[0]) + " --one " + method + " --instances " + std::to_string(n) +
                                        " --rays " + std::to_string(rays);
            FILE* child = popen(command.c_str(), "r");
            char line[256] = {};
            const bool ok = child && std::fgets(line, sizeof line, child);
            if (child) pclose(child);
            double build = 0, bytes = 0, mrays = 0, tSum = 0;
            size_t hits = 0;
            if (!ok || std::sscanf(line, "%lf %lf %lf %zu %lf", &build, &bytes, &mrays, &hits, &tSum) != 5) {
                std::fprintf(stderr, "instancing_bench: the %s run failed\n", method);
                return 1;
            }
            std::printf("| %zu | %s | %.3f | %.0f | %.2f | %zu | %.6g |\n", n,
                        std::string(method) == "ours" ? "Penumbra (user-geometry instance set)" : "Embree native instances",
                        build, bytes, mrays, hits, tSum);
            std::fflush(stdout);
        }
    return 0;
}
