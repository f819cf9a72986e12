// integrator_bench (tools/integrator_bench.sh): the integrator's cost against bare Embree tracing
// the same ray workload, and the render's speed-up from 1 to 2 threads.
//
// Each scene is loaded with loadScene (the overrides film.width/height and render.spp from
// --resolution WxH, default 320x240, and --spp N, default 16; everything else is the scene's own,
// so the default fixed count of shadow rays per quad light by area sampling; adaptive counts are
// refused) and timed two ways, at 1 and 2 threads
// (ThreadLimit, a tbb::global_control; the column "own cores", CPU time / wall time, confirms the limit):
//  - integrator: renderImage(scene, Accel, camera, settings, film), the full render with the
//    scene's AOVs; RenderStats::seconds and RenderStats::rays.
//  - bare Embree: the very Embree scene Accel built from the RenderScene (Accel::embreeScene(), so
//    it has every kind of geometry the scene has), traced with bare Embree calls over the same
//    tiles with the same parallelFor. Per pixel, the integrator's camera samples (StratumGrid
//    strata, jitter from the same SampleStream keys): one rtcIntersect1 each; at a hit that is not
//    an emitter, for each light in scene order, the shadow rays the integrator would trace: point
//    light 1 (rtcOccluded1); quad light n (render.shadow_samples) toward jittered points of the
//    quad in StratumGrid::forSpp(n) strata, kept where the point faces the hit and the hit sees
//    the light's front, traced as rtcOccluded1/4/8/16 packets chosen by the count as
//    Accel::occluded does. This replicates the WORKLOAD (ray kinds,
//    counts, packet widths, origins and targets on the same surfaces), not the exact rays: the
//    integrator's light points are Sobol', its origins are offset by error bounds and its culling
//    uses the shading normal. Both ray counts are printed and should agree within a few %.
// Runs: one untimed warm-up, then --runs N (default 5), each run doing, for 1 then 2 threads, the
// integrator then the bare pass, back to back. Reported: median seconds; "ratio", the median of the
// per-run integrator/bare ratios; "speed-up", the median of the per-run 1-thread/2-thread ratios
// (back-to-back pairs cancel slow drifts in machine load); the same from each series' fastest run
// (the least disturbed, on a shared machine); the cores the runs got and what other processes and
// the hypervisor took meanwhile (CpuClock). Output: markdown tables on stdout, every run on stderr.
#include <embree3/rtcore.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "accel/accel.h"
#include "core/fpu.h"
#include "core/parallel.h"
#include "integrator/pixel_sampler.h"
#include "integrator/renderer.h"
#include "math/hash.h"
#include "scene/loader.h"

namespace penumbra {
namespace {

// A light as the bare pass needs it: a point, or a quad emitting toward `normal`.
struct BareLight {
    bool point = false;
    Vec3 position;  // point light
    Parallelogram quad;
    Vec3 normal;
};

struct Counts {
    uint64_t camera = 0, shadow = 0;
};

// `count` (1..16) shadow rays from o to targets[i] (t in (0, 1)) as one packet.
template <int N, typename Packet, typename Trace>
void occludedPacket(RTCScene scene, const Vec3& o, const Vec3* targets, int count, Trace trace) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    alignas(64) int valid[N];
    alignas(64) Packet p;
    for (int i = 0; i < N; ++i) {
        const Vec3 d = targets[std::min(i, count - 1)] - o;
        valid[i] = i < count ? -1 : 0;
        p.org_x[i] = o.x, p.org_y[i] = o.y, p.org_z[i] = o.z;
        p.dir_x[i] = d.x, p.dir_y[i] = d.y, p.dir_z[i] = d.z;
        p.tnear[i] = 0, p.tfar[i] = 1, p.time[i] = 0;
        p.mask[i] = Accel::kSurfaceMask, p.id[i] = unsigned(i), p.flags[i] = 0;
    }
    trace(valid, scene, &context, &p);
}

// `count` shadow rays in packets of at most 16, as Accel::occluded splits them.
void occludedRays(RTCScene scene, const Vec3& o, const Vec3* targets, int count) {
    for (; count > 16; targets += 16, count -= 16) occludedPacket<16, RTCRay16>(scene, o, targets, 16, rtcOccluded16);
    if (count == 1) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        const Vec3 d = targets[0] - o;
        RTCRay r{o.x, o.y, o.z, 0, d.x, d.y, d.z, 0, 1, Accel::kSurfaceMask, 0, 0};
        rtcOccluded1(scene, &context, &r);
    } else if (count <= 4) {
        occludedPacket<4, RTCRay4>(scene, o, targets, count, rtcOccluded4);
    } else if (count <= 8) {
        occludedPacket<8, RTCRay8>(scene, o, targets, count, rtcOccluded8);
    } else if (count > 0) {
        occludedPacket<16, RTCRay16>(scene, o, targets, count, rtcOccluded16);
    }
}

// The scene as the bare pass sees it: Embree's handle, and which geometry ids emit.
struct BareScene {
    RTCScene scene;
    const Accel& accel;
    // Hits inside instances are never emitters (prototypes hold no lights). Their Ng stays in
    // the prototype's space here, as a bare tracer that skips shading would leave it.
    bool isEmitter(const RTCHit& hit) const {
        return hit.instID[0] == RTC_INVALID_GEOMETRY_ID && accel.geometry(hit.geomID).isEmitter();
    }
};

// One tile of the bare pass (renderImage's tile t).
Counts bareTile(const BareScene& bare, const std::vector<BareLight>& lights, const PerspectiveCamera& camera,
                const RenderSettings& settings, const PixelBounds& w, int tilesX, size_t t) {
    const ScopedFlushDenormals ftz;
    const StratumGrid grid = StratumGrid::forSpp(settings.spp);
    const int tile = std::max(1, settings.tileSize);
    const int x0 = w.x0 + int(t % size_t(tilesX)) * tile, y0 = w.y0 + int(t / size_t(tilesX)) * tile;
    Counts n;
    const StratumGrid lightGrid = StratumGrid::forSpp(settings.shadow.maxSamples);
    std::vector<Vec3> targets(size_t(std::max(1, settings.shadow.maxSamples)));
    for (int y = y0; y < std::min(y0 + tile, w.y1); ++y)
        for (int x = x0; x < std::min(x0 + tile, w.x1); ++x) {
            const uint64_t pixelKey = hashWords(settings.seed, uint64_t(uint32_t(x)) << 32 | uint32_t(y));
            for (int s = 0; s < grid.count(); ++s) {
                SampleStream stream(hashWords(pixelKey, uint64_t(s)));
                float ox, oy;
                const float jx = stream.next(), jy = stream.next();
                grid.position(s, jx, jy, ox, oy);
                const Ray ray = camera.generateRay(float(x) + ox, float(y) + oy);
                RTCIntersectContext context;
                rtcInitIntersectContext(&context);
                RTCRayHit rh;
                rh.ray = {ray.o.x, ray.o.y, ray.o.z, 0, ray.d.x, ray.d.y, ray.d.z, 0,
                          std::numeric_limits<float>::infinity(), Accel::kAllMask, 0, 0};
                rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                rtcIntersect1(bare.scene, &context, &rh);
                ++n.camera;
                if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID || bare.isEmitter(rh.hit)) continue;
                const Vec3 p = ray.at(rh.ray.tfar);
                Vec3 ng = normalize(Vec3{rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z});
                if (dot(ng, ray.d) > 0) ng = -ng;
                const Vec3 o = p + ng * (1e-4f * (1 + maxComponent(abs(p))));
                for (const BareLight& l : lights) {
                    int count = 0;
                    if (l.point) {
                        if (dot(ng, l.position - p) > 0) targets[count++] = l.position;
                    } else {
                        for (int i = 0; i < settings.shadow.maxSamples; ++i) {
                            float u, v;
                            const float ju = stream.next(), jv = stream.next();
                            lightGrid.position(i, ju, jv, u, v);
                            const Vec3 q = l.quad.point(u, v);
                            if (dot(ng, q - p) > 0 && dot(p - q, l.normal) > 0) targets[count++] = q;
                        }
                    }
                    occludedRays(bare.scene, o, targets.data(), count);
                    n.shadow += uint64_t(count);
                }
            }
        }
    return n;
}

struct Timed {
    double seconds = 0;
    Counts rays;
};

Timed bareRender(const BareScene& bare, const std::vector<BareLight>& lights, const PerspectiveCamera& camera,
                 const RenderSettings& settings, const PixelBounds& w) {
    const auto start = std::chrono::steady_clock::now();
    const int tile = std::max(1, settings.tileSize);
    const int tilesX = (w.width() + tile - 1) / tile, tilesY = (w.height() + tile - 1) / tile;
    std::vector<Counts> perTile(size_t(tilesX) * size_t(tilesY));
    parallelFor(perTile.size(), [&](size_t t) { perTile[t] = bareTile(bare, lights, camera, settings, w, tilesX, t); });
    Timed r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const Counts& c : perTile) r.rays.camera += c.camera, r.rays.shadow += c.shadow;
    return r;
}

// CPU seconds so far: this process's (all threads, user + system, getrusage) and the whole
// machine's busy and stolen time (/proc/stat, 10 ms ticks). Over a run, own CPU / wall is the cores
// the run got; (machine busy - own) / wall the cores other processes used meanwhile; steal / wall
// what the hypervisor took.
struct CpuClock {
    double own = 0, busy = 0, steal = 0;
    static CpuClock now() {
        CpuClock c;
        rusage u;
        getrusage(RUSAGE_SELF, &u);
        c.own = double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
        unsigned long long v[8] = {};  // user nice system idle iowait irq softirq steal
        if (std::FILE* f = std::fopen("/proc/stat", "r")) {
            if (std::fscanf(f, "cpu %llu %llu %llu %llu %llu %llu %llu %llu", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5],
                            &v[6], &v[7]) != 8)
                v[0] = v[1] = v[2] = v[5] = v[6] = v[7] = 0;
            std::fclose(f);
        }
        const double tick = 1.0 / double(sysconf(_SC_CLK_TCK));
        c.busy = double(v[0] + v[1] + v[2] + v[5] + v[6]) * tick;
        c.steal = double(v[7]) * tick;
        return c;
    }
};

// Cores used over `wall` seconds between two clocks: by this process, by others, stolen.
struct Cores {
    double own, others, steal;
};
Cores coresBetween(const CpuClock& a, const CpuClock& b, double wall) {
    return {(b.own - a.own) / wall, std::max(0.0, (b.busy - a.busy) - (b.own - a.own)) / wall, (b.steal - a.steal) / wall};
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// The runs of one scene at one thread count.
struct Series {
    std::vector<double> integrator, bare;            // wall seconds per run
    std::vector<Cores> integratorCores, bareCores;  // per run
    RayCounts integratorRays;
    Counts bareRays;
};

}  // namespace
}  // namespace penumbra

int main(int argc, char** argv) {
    using namespace penumbra;
    std::string resolution = "320x240", spp = "16";
    int runs = 5;
    std::vector<std::string> scenes;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--resolution" && i + 1 < argc) resolution = argv[++i];
        else if (a == "--spp" && i + 1 < argc) spp = argv[++i];
        else if (a == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
        else if (!a.empty() && a[0] != '-') scenes.push_back(a);
        else {
            std::fprintf(stderr, "usage: integrator_bench [--resolution WxH] [--spp N] [--runs N] SCENE.json...\n");
            return 2;
        }
    }
    const size_t x = resolution.find('x');
    if (scenes.empty() || x == std::string::npos) {
        std::fprintf(stderr, "usage: integrator_bench [--resolution WxH] [--spp N] [--runs N] SCENE.json...\n");
        return 2;
    }
    const std::vector<std::string> overrides = {"film.width=" + resolution.substr(0, x),
                                                "film.height=" + resolution.substr(x + 1), "render.spp=" + spp};
    std::vector<std::array<Series, 2>> results;  // per scene, [1 thread, 2 threads]
    for (const std::string& path : scenes) {
        LoadedScene loaded;
        try {
            loaded = loadScene(path, overrides);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "integrator_bench: %s\n", e.what());
            return 1;
        }
        if (loaded.render.shadow.minSamples != loaded.render.shadow.maxSamples) {
            std::fprintf(stderr, "integrator_bench: %s: adaptive shadow_samples (min != max) have no fixed workload to replay\n",
                         path.c_str());
            return 1;
        }
        const RenderScene& scene = loaded.scene;
        const Accel accel(scene.geometries);
        const BareScene bare{accel.embreeScene(), accel};
        std::vector<BareLight> lights;
        for (const auto& light : scene.lights) {
            BareLight l;
            if (const auto* q = dynamic_cast<const QuadLight*>(light.get())) {
                l.quad = q->shape();
                l.normal = q->shape().normal();
            } else {  // a point light: its position is the target of any sample
                const float zero = 0;
                LightSamples samples;
                light->sample(Vec3{}, 1, &zero, &zero, samples);
                l.point = true;
                l.position = samples.pLight[0];
            }
            lights.push_back(l);
        }
        const PerspectiveCamera camera(loaded.camera, loaded.film.width, loaded.film.height);
        std::array<Series, 2> series;
        for (int r = -1; r < runs; ++r)  // r = -1: the untimed warm-up
            for (int threads : {1, 2}) {
                const ThreadLimit limit(threads);
                Film film(loaded.film.width, loaded.film.height, loaded.film.window, loaded.output.aovs);
                const CpuClock c0 = CpuClock::now();
                const RenderStats stats = renderImage(scene, accel, camera, loaded.render, film);
                const CpuClock c1 = CpuClock::now();
                const Timed b = bareRender(bare, lights, camera, loaded.render, loaded.film.window);
                const CpuClock c2 = CpuClock::now();
                const Cores ci = coresBetween(c0, c1, stats.seconds), cb = coresBetween(c1, c2, b.seconds);
                std::fprintf(stderr,
                             "%s, %d thread(s), run %d: integrator %.3f s (cores: own %.2f, others %.2f, stolen %.2f), "
                             "bare %.3f s (own %.2f, others %.2f, stolen %.2f)\n",
                             path.c_str(), threads, r, stats.seconds, ci.own, ci.others, ci.steal, b.seconds, cb.own,
                             cb.others, cb.steal);
                if (r < 0) continue;
                Series& s = series[threads - 1];
                s.integrator.push_back(stats.seconds);
                s.bare.push_back(b.seconds);
                s.integratorCores.push_back(ci);
                s.bareCores.push_back(cb);
                s.integratorRays = stats.rays;
                s.bareRays = b.rays;
            }
        results.push_back(series);
    }

    // Per-run ratios (each run's integrator and bare pass, or 1- and 2-thread render, ran back to back).
    auto medianRatio = [](const std::vector<double>& a, const std::vector<double>& b) {
        std::vector<double> q;
        for (size_t i = 0; i < a.size(); ++i) q.push_back(a[i] / b[i]);
        return median(q);
    };
    auto least = [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); };
    auto most = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); };
    std::printf("### Integrator against bare Embree (same ray workload), %s, %s spp, %d runs\n\n",
                resolution.c_str(), spp.c_str(), runs);
    std::printf("| scene | threads | integrator s | bare Embree s | ratio | ratio of fastest runs | integrator Mrays/s "
                "| bare Mrays/s | camera rays int / bare | shadow rays int / bare | shadow Δ | own cores int / bare "
                "| other + stolen cores, median / max | ratio ≤ 1.5× |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|:---:|\n");
    for (size_t i = 0; i < scenes.size(); ++i)
        for (int t = 0; t < 2; ++t) {
            const Series& s = results[i][size_t(t)];
            const double ti = median(s.integrator), tb = median(s.bare), ratio = medianRatio(s.integrator, s.bare);
            const double ni = double(s.integratorRays.total()), nb = double(s.bareRays.camera + s.bareRays.shadow);
            std::vector<double> ownI, ownB, interference;
            for (const Cores& c : s.integratorCores) ownI.push_back(c.own), interference.push_back(c.others + c.steal);
            for (const Cores& c : s.bareCores) ownB.push_back(c.own), interference.push_back(c.others + c.steal);
            std::printf("| %s | %d | %.3f | %.3f | %.2f× | %.2f× | %.1f | %.1f | %.3fM / %.3fM | %.3fM / %.3fM "
                        "| %+.2f %% | %.2f / %.2f | %.2f / %.2f | %s |\n",
                        scenes[i].c_str(), t + 1, ti, tb, ratio, least(s.integrator) / least(s.bare), ni / ti * 1e-6,
                        nb / tb * 1e-6, s.integratorRays.camera * 1e-6, s.bareRays.camera * 1e-6,
                        s.integratorRays.shadow * 1e-6, s.bareRays.shadow * 1e-6,
                        100.0 * (double(s.bareRays.shadow) / double(s.integratorRays.shadow) - 1), median(ownI),
                        median(ownB), median(interference), most(interference), ratio <= 1.5 ? "yes" : "no");
        }
    std::printf("\n### Thread scaling of renderImage, 1 → 2 threads, %s, %s spp, %d runs\n\n", resolution.c_str(),
                spp.c_str(), runs);
    std::printf("| scene | 1 thread s | 2 threads s | speed-up | min … max | speed-up of fastest runs "
                "| bare Embree speed-up | speed-up ≥ 1.9× |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|:---:|\n");
    for (size_t i = 0; i < scenes.size(); ++i) {
        const Series &one = results[i][0], &two = results[i][1];
        std::vector<double> speedups;
        for (size_t r = 0; r < one.integrator.size(); ++r) speedups.push_back(one.integrator[r] / two.integrator[r]);
        const double speedup = median(speedups);
        std::printf("| %s | %.3f | %.3f | %.2f× | %.2f … %.2f | %.2f× | %.2f× | %s |\n", scenes[i].c_str(),
                    median(one.integrator), median(two.integrator), speedup, least(speedups), most(speedups),
                    least(one.integrator) / least(two.integrator), medianRatio(one.bare, two.bare),
                    speedup >= 1.9 ? "yes" : "no");
    }
    return 0;
}
