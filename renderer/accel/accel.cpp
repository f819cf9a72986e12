#include "accel/accel.h"

#include <embree3/rtcore.h>
#include <emmintrin.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <deque>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "accel/analytic_adapter.h"
#include "accel/embree_ray.h"
#include "accel/instance_adapter.h"
#include "core/check.h"
#include "core/error.h"
#include "core/fpu.h"
#include "core/work_counters.h"
#include "geometry/plane_crossing.h"
#include "math/batch.h"

namespace penumbra {

namespace {

// Embree's intersect context with what the rays of the call leave beside it (one ray, or a
// batch of shadow rays from one point: one primitive for all). Embree hands the filter back the
// very context it was given, and the instance adapter passes it on into the prototype's scene.
struct SpawnContext {
    RTCIntersectContext embree;
    PrimitiveRef leaving;
};

// A native geometry's vertices and indices as Embree reads them: the filter's user data.
struct NativeBuffers {
    const Vec3* positions;
    const uint32_t* indices;
    unsigned corners;  // 3 (triangles) or 4 (quads)

    Vec3 vertex(unsigned prim, unsigned corner) const { return positions[indices[corners * size_t(prim) + corner]]; }
};

// Whether the hit in lane i is one dropFalseHits drops.
bool isFalseHit(const RTCFilterFunctionNArguments* args, unsigned i) {
    const auto* context = reinterpret_cast<const SpawnContext*>(args->context);
    const auto* buffers = static_cast<const NativeBuffers*>(args->geometryUserPtr);
    const PrimitiveRef& leaving = context->leaving;
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    if (RTCHitN_geomID(args->hit, args->N, i) == leaving.geomID && prim == leaving.primID &&
        RTCHitN_instID(args->hit, args->N, i, 0) == leaving.instID)
        return true;
    // The triangle hit; Embree splits a quad into (v0, v1, v3) where u + v <= 1 and (v2, v3, v1).
    unsigned a = 0, b = 1, c = 2;
    if (buffers->corners == 4) {
        const bool second = RTCHitN_u(args->hit, args->N, i) + RTCHitN_v(args->hit, args->N, i) > 1;
        a = second ? 2 : 0;
        b = second ? 3 : 1;
        c = second ? 1 : 3;
    }
    const Vec3 o(RTCRayN_org_x(args->ray, args->N, i), RTCRayN_org_y(args->ray, args->N, i),
                 RTCRayN_org_z(args->ray, args->N, i));
    const Vec3 d(RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                 RTCRayN_dir_z(args->ray, args->N, i));
    return !reachesPlaneAhead(o, d, buffers->vertex(prim, a), buffers->vertex(prim, b), buffers->vertex(prim, c));
}

// The lanes of a filter call that are valid (−1; the others are 0), as bits: Embree calls the
// filter with all N lanes of a packet (4, 8 or 16), mostly one of them valid, and reading their
// sign bits four at a time spares a test and branch per lane (a sixth of the filter's work).
uint32_t validLanes(const int* valid, unsigned n) {
    if (n % 4 != 0) return n == 1 && valid[0] == -1 ? 1 : 0;  // one ray (N is 1, 4, 8 or 16)
    uint32_t lanes = 0;
    for (unsigned j = 0; j < n; j += 4) {
        const __m128 four = _mm_castsi128_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(valid + j)));
        lanes |= uint32_t(_mm_movemask_ps(four)) << j;
    }
    return lanes;
}

// For rays spawned at a surface: drops the hits on native (flat) primitives that exact
// arithmetic says are not there — the primitive the ray leaves, which it cannot meet again, and
// any other whose plane lies behind the origin (reachesPlaneAhead), as a neighbour across a
// shared edge does while Embree's float test, rounding relative to that neighbour's vertices,
// may still find it. The ray tested is the one traced, in the space of the scene it is traced in
// (object space inside an instance), so the plane and the origin are compared where Embree
// compared them. Analytic geometry never comes here (its callbacks run no filter): a refracted
// ray meets its own solid again.
void dropFalseHits(const RTCFilterFunctionNArguments* args) {
    for (uint32_t lanes = validLanes(args->valid, args->N); lanes != 0; lanes &= lanes - 1) {
        const unsigned i = unsigned(__builtin_ctz(lanes));
        if (isFalseHit(args, i)) args->valid[i] = 0;
    }
}

// A context for rays that leave `leaving`: it runs dropFalseHits when they were spawned at a
// surface.
void initContext(SpawnContext& context, const PrimitiveRef& leaving) {
    rtcInitIntersectContext(&context.embree);
    context.leaving = leaving;
    if (!leaving.isNone()) context.embree.filter = &dropFalseHits;
}

// The first error Embree reported on any thread. Embree calls the error function on the thread
// whose call failed, so it is written under a lock; `any` lets the hot path look without one.
class EmbreeErrors {
  public:
    void record(RTCError code, const char* message) {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (first_.empty()) first_ = "Embree error " + std::to_string(int(code)) + ": " + (message ? message : "");
        any_.store(true, std::memory_order_release);
    }
    void check(const char* step) const {
        if (!any_.load(std::memory_order_acquire)) return;
        const std::lock_guard<std::mutex> lock(mutex_);
        throw Error(std::string("while ") + step + ": " + first_);
    }

  private:
    mutable std::mutex mutex_;
    std::string first_;
    std::atomic<bool> any_{false};
};

// The value after "label :" on the first line at or after `from` that starts with it.
std::string field(const std::string& text, const std::string& label, size_t from = 0) {
    for (size_t at = text.find(label, from); at != std::string::npos; at = text.find(label, at + 1)) {
        const size_t colon = text.find(':', at), end = text.find('\n', at);
        if (colon == std::string::npos || colon > end) continue;
        std::string value = text.substr(colon + 1, end - colon - 1);
        value.erase(0, value.find_first_not_of(' '));
        value.erase(value.find_last_not_of(' ') + 1);
        return value;
    }
    return "";
}

std::vector<std::string> words(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

// Embree 3 has no query for the ISA it dispatches to; its verbose report (printed on std::cout
// by rtcNewDevice) lists what the CPU supports and what the build was compiled for, under
// "Config" after any restriction the configuration made (isa=…), and Embree uses the best ISA
// in both.
EmbreeInfo parseVerboseReport(const std::string& report, const std::string& config) {
    EmbreeInfo info;
    info.config = config;
    const std::vector<std::string> title = words(report.substr(0, report.find('\n', report.find("Embree"))));
    for (size_t i = 0; i + 1 < title.size(); ++i)
        if (title[i] == "Kernels") info.version = title[i + 1];
    info.build = field(report, "Compiler") + ", " + field(report, "Build");
    const size_t section = report.find("Config");
    const size_t targets = report.find("Targets", section);
    const size_t supportedEnd = report.find("(supported)", targets), compiledEnd = report.find("(compile time enabled)", targets);
    if (section == std::string::npos || targets == std::string::npos || supportedEnd == std::string::npos ||
        compiledEnd == std::string::npos)
        return info;
    const size_t supportedStart = report.find(':', targets) + 1;
    const size_t compiledStart = report.find('\n', supportedEnd) + 1;
    const std::vector<std::string> supported = words(report.substr(supportedStart, supportedEnd - supportedStart));
    const std::vector<std::string> compiled = words(report.substr(compiledStart, compiledEnd - compiledStart));
    for (const std::string& isa : supported) info.supportedIsas += (info.supportedIsas.empty() ? "" : " ") + isa;
    for (const std::string& isa : compiled) {
        info.compiledIsas += (info.compiledIsas.empty() ? "" : " ") + isa;
        if (std::find(supported.begin(), supported.end(), isa) != supported.end()) info.isa = isa;
    }
    info.tasking = field(report, "Tasking", section);
    return info;
}

}  // namespace

struct Accel::Impl {
    RTCDevice device = nullptr;
    RTCScene rtcScene = nullptr;
    std::vector<const Geometry*> geometries;  // by Embree geometry id: the index in the list
    std::map<const Prototype*, RTCScene> prototypes;  // each instanced prototype's scene, built once
    std::vector<std::unique_ptr<InstanceBinding>> bindings;  // in instance-number order
    std::vector<std::unique_ptr<NativeBuffers>> nativeBuffers;
    uint64_t instanceCount = 0;
    std::vector<int> kindSlots;             // by geometry id of the top-level scene: the WorkCounters slot of its kind
    std::vector<int> bindingKindSlots;      // by binding: the slot of its instance set's kind
    std::vector<Accel::Kind> kinds;         // by slot
    std::deque<AnalyticBinding> analytic;   // the analytic sets' user data (a deque never moves them)
    std::atomic<int64_t> bytes{0};
    EmbreeErrors errors;
    EmbreeInfo info;

    ~Impl() {
        if (rtcScene) rtcReleaseScene(rtcScene);
        for (const auto& [prototype, scene] : prototypes) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }

    static void onError(void* user, RTCError code, const char* message) {
        static_cast<Impl*>(user)->errors.record(code, message);
    }
    static bool onMemory(void* user, ssize_t delta, bool) {
        static_cast<Impl*>(user)->bytes.fetch_add(int64_t(delta), std::memory_order_relaxed);
        return true;  // never refuse an allocation; the number is for reporting
    }

    RTCScene newScene() {
        RTCScene scene = rtcNewScene(device);
        // ROBUST: watertight triangle and quad tests, so rays through shared edges and the light
        // quad's diagonal never slip through. CONTEXT_FILTER_FUNCTION: for spawned rays,
        // dropFalseHits (initContext), also inside instances.
        rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
        errors.check("creating a scene");
        return scene;
    }

    // A native kind's buffers, shared with Embree (read in place, no copy) — or, when the kind
    // left no padding after its vertices (IndexedBuffers), copied into Embree's padded own.
    RTCGeometry nativeGeometry(const NativeGeometry& g, RTCGeometryType type, RTCFormat indexFormat, int perPrimitive) {
        const IndexedBuffers b = g.buffers();
        RTCGeometry geom = rtcNewGeometry(device, type);
        errors.check("creating a geometry");
        const Vec3* positions = b.positions;
        if (b.vertexCapacity > b.vertexCount) {
            rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, b.positions, 0, sizeof(Vec3),
                                       b.vertexCount);
        } else {
            auto* vertices = static_cast<Vec3*>(
                rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, sizeof(Vec3), b.vertexCount));
            errors.check("allocating a vertex buffer");
            std::copy_n(b.positions, b.vertexCount, vertices);
            positions = vertices;
        }
        rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, indexFormat, b.indices, 0, perPrimitive * sizeof(uint32_t),
                                   b.primitiveCount);
        errors.check("sharing geometry buffers");
        nativeBuffers.push_back(std::make_unique<NativeBuffers>(NativeBuffers{positions, b.indices, unsigned(perPrimitive)}));
        rtcSetGeometryUserData(geom, nativeBuffers.back().get());
        return geom;
    }

    // A user geometry of `count` primitives whose callbacks are Adapter's, with `user` as data.
    template <typename Adapter>
    RTCGeometry userGeometry(size_t count, void* user) {
        RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
        errors.check("creating a geometry");
        rtcSetGeometryUserPrimitiveCount(geom, unsigned(count));
        rtcSetGeometryUserData(geom, user);
        rtcSetGeometryBoundsFunction(geom, &Adapter::bounds, nullptr);
        rtcSetGeometryIntersectFunction(geom, &Adapter::intersect);
        rtcSetGeometryOccludedFunction(geom, &Adapter::occluded);
        return geom;
    }

    int kindSlot(const Geometry& g) {
        const auto it = std::find_if(kinds.begin(), kinds.end(), [&](const Accel::Kind& k) { return k.name == g.kind(); });
        if (it != kinds.end()) return int(it - kinds.begin());
        if (kinds.size() == size_t(WorkCounters::kKinds)) return WorkCounters::kKinds - 1;
        kinds.push_back({g.kind(), g.representation() == Representation::Analytic});
        return int(kinds.size()) - 1;
    }

    // The prototype's scene, built on first use (a prototype no instance uses costs nothing).
    RTCScene prototypeScene(const Prototype& prototype) {
        RTCScene& scene = prototypes[&prototype];
        if (scene) return scene;
        scene = newScene();
        for (size_t i = 0; i < prototype.geometries.size(); ++i) add(scene, *prototype.geometries[i], unsigned(i));
        rtcCommitScene(scene);
        errors.check("building a prototype's BVH");
        return scene;
    }

    RTCGeometry instances(const InstanceSet& set) {
        if (instanceCount + set.primitiveCount() >= RTC_INVALID_GEOMETRY_ID)
            throw Error("more than " + std::to_string(RTC_INVALID_GEOMETRY_ID - 1) + " instances in one scene");
        auto binding = std::make_unique<InstanceBinding>();
        binding->set = &set;
        binding->prototype = prototypeScene(set.prototype());
        binding->firstNumber = uint32_t(instanceCount);
        instanceCount += set.primitiveCount();
        bindings.push_back(std::move(binding));
        bindingKindSlots.push_back(kindSlot(set));
        return userGeometry<InstanceAdapter>(set.primitiveCount(), bindings.back().get());
    }

    // Registers g in `scene` under geometry id `id` (its index in its list).
    void add(RTCScene scene, const Geometry& g, unsigned id) {
        if (g.primitiveCount() == 0) return;
        RTCGeometry geom = nullptr;
        switch (g.representation()) {
            case Representation::Triangles:
                geom = nativeGeometry(static_cast<const NativeGeometry&>(g), RTC_GEOMETRY_TYPE_TRIANGLE, RTC_FORMAT_UINT3, 3);
                break;
            case Representation::Quads:
                geom = nativeGeometry(static_cast<const NativeGeometry&>(g), RTC_GEOMETRY_TYPE_QUAD, RTC_FORMAT_UINT4, 4);
                break;
            case Representation::Analytic:
                geom = userGeometry<AnalyticAdapter>(
                    g.primitiveCount(), &analytic.emplace_back(AnalyticBinding{&static_cast<const AnalyticGeometry&>(g), kindSlot(g)}));
                break;
            case Representation::Instances: {
                const auto& set = static_cast<const InstanceSet&>(g);
                if (set.prototype().primitiveCount() == 0) return;  // nothing to see
                geom = instances(set);
                break;
            }
        }
        rtcSetGeometryMask(geom, g.isEmitter() ? kEmitterMask : kSurfaceMask);
        rtcCommitGeometry(geom);
        rtcAttachGeometryByID(scene, geom, id);
        rtcReleaseGeometry(geom);
        errors.check("adding geometry");
    }

    // The index of the binding of the instance numbered `number`.
    size_t bindingIndexOf(uint32_t number) const {
        const auto after = std::upper_bound(bindings.begin(), bindings.end(), number,
                                            [](uint32_t n, const auto& b) { return n < b->firstNumber; });
        DCHECK(after != bindings.begin());
        return size_t(after - bindings.begin()) - 1;
    }
};

Accel::Accel(const GeometryList& geometries, const std::string& embreeConfig) : impl_(std::make_unique<Impl>()) {
    const auto start = std::chrono::steady_clock::now();
    Impl& s = *impl_;
    {
        // The verbose report is captured, not printed (nothing else writes std::cout meanwhile:
        // the summary and --stats use stdio). The configuration given comes after verbose=1,
        // so it can ask for more.
        const ScopedFlushDenormals ftz;  // or Embree's report warns that they are off
        std::ostringstream report;
        std::streambuf* const console = std::cout.rdbuf(report.rdbuf());
        s.device = rtcNewDevice(("verbose=1" + (embreeConfig.empty() ? "" : "," + embreeConfig)).c_str());
        std::cout.rdbuf(console);
        s.info = parseVerboseReport(report.str(), embreeConfig);
    }
    if (!s.device)
        throw Error("cannot create the Embree device (error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")" +
                    (embreeConfig.empty() ? "" : " with --embree-config \"" + embreeConfig + "\""));
    rtcSetDeviceErrorFunction(s.device, &Impl::onError, &s);
    rtcSetDeviceMemoryMonitorFunction(s.device, &Impl::onMemory, &s);
    s.rtcScene = s.newScene();
    s.geometries.reserve(geometries.size());
    for (size_t i = 0; i < geometries.size(); ++i) {
        s.geometries.push_back(geometries[i].get());
        s.kindSlots.push_back(s.kindSlot(*geometries[i]));
        s.add(s.rtcScene, *geometries[i], unsigned(i));
    }
    rtcCommitScene(s.rtcScene);
    s.errors.check("building the BVH");
    buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Accel::~Accel() = default;

size_t Accel::embreeBytes() const { return size_t(std::max<int64_t>(0, impl_->bytes.load())); }

RTCSceneTy* Accel::embreeScene() const { return impl_->rtcScene; }

const Geometry& Accel::geometry(uint32_t geomID) const { return *impl_->geometries[geomID]; }

const std::vector<Accel::Kind>& Accel::kinds() const { return impl_->kinds; }

const EmbreeInfo& Accel::embreeInfo() const { return impl_->info; }

void Accel::checkErrors(const char* step) const { impl_->errors.check(step); }

bool Accel::intersect(const Ray& ray, HitRecord& hit) const {
    SpawnContext context;
    initContext(context, ray.leaving);
    RTCRayHit rh;
    fillRay(ray, kAllMask, rh.ray);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->rtcScene, &context.embree, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    hit.t = rh.ray.tfar;
    hit.u = rh.hit.u;
    hit.v = rh.hit.v;
    hit.ng = {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z};
    hit.geomID = rh.hit.geomID;
    hit.primID = rh.hit.primID;
    hit.instID = rh.hit.instID[0];
    return true;
}

namespace {

// Whether a non-emitting surface blocks the ray, traced with the context given.
bool occludedRay(RTCScene scene, SpawnContext& context, const Ray& ray) {
    RTCRay r;
    fillRay(ray, Accel::kSurfaceMask, r);
    rtcOccluded1(scene, &context.embree, &r);
    return r.tfar == -std::numeric_limits<float>::infinity();
}

// N floats from `from` to `to`, both aligned to N floats (at most 8: a packet's component
// array, and a batch's lanes from a packet's first), as whole vectors of up to 8: one load and one
// store each for AVX2. A plain loop or memcpy is copied in 16-byte pieces (GCC's tuning for
// any x86-64), twice the instructions.
template <int N>
inline void copyLanes(const float* from, float* to) {
    constexpr int kChunk = N < 8 ? N : 8;
    typedef float Lanes __attribute__((vector_size(kChunk * sizeof(float))));
    for (int i = 0; i < N; i += kChunk) *reinterpret_cast<Lanes*>(to + i) = *reinterpret_cast<const Lanes*>(from + i);
}

// Traces rays [base, base + count) of the batch, count ≤ N, as one Embree packet of width N (4,
// 8 or 16): straight copies of the batch's arrays; lanes past `count` repeat the last ray and
// are masked off by `valid`. Inlined into occludedBatch, in each of its versions.
template <int N, typename Packet, typename Trace>
inline __attribute__((always_inline)) void occludedPacket(RTCScene scene, SpawnContext& context,
                                                          const ShadowRays& rays, int base, int count,
                                                          uint8_t* blocked, Trace trace) {
    alignas(64) int valid[N];
    alignas(64) Packet packet;
    const float tnear = embreeTnear(0);
    // All N lanes as straight copies (ShadowRays keeps every lane initialised), then the lanes
    // past `count` repeat its last ray. Every packet but the last is 16 wide, so `base` is a
    // multiple of 16 and its lanes are as aligned as ShadowRays' arrays.
    DCHECK_LE(base + N, ShadowRays::kMax);
    DCHECK_EQ(base % 16, 0);
    copyLanes<N>(rays.o.x + base, packet.org_x);
    copyLanes<N>(rays.o.y + base, packet.org_y);
    copyLanes<N>(rays.o.z + base, packet.org_z);
    copyLanes<N>(rays.d.x + base, packet.dir_x);
    copyLanes<N>(rays.d.y + base, packet.dir_y);
    copyLanes<N>(rays.d.z + base, packet.dir_z);
    for (int i = count; i < N; ++i) {
        const int last = base + count - 1;
        packet.org_x[i] = rays.o.x[last];
        packet.org_y[i] = rays.o.y[last];
        packet.org_z[i] = rays.o.z[last];
        packet.dir_x[i] = rays.d.x[last];
        packet.dir_y[i] = rays.d.y[last];
        packet.dir_z[i] = rays.d.z[last];
    }
    for (int i = 0; i < N; ++i) {
        valid[i] = i < count ? -1 : 0;
        packet.tnear[i] = tnear;
        packet.tfar[i] = 1;
        packet.time[i] = 0;
        packet.mask[i] = Accel::kSurfaceMask;
        packet.id[i] = 0;
        packet.flags[i] = 0;
    }
    trace(valid, scene, &context.embree, &packet);
    // All N lanes, a fixed count (vector instructions); those past `count` are the next packet's
    // or past rays.count, which no caller reads. Through a pointer to the packet's first byte (an
    // int index base + i would be sign-extended per lane, and the lanes' addresses not seen as
    // consecutive), and as a loop (unrolled early, its byte stores were left scalar).
    uint8_t* const out = blocked + base;
#pragma GCC unroll 1
    for (int i = 0; i < N; ++i) out[i] = packet.tfar[i] == -std::numeric_limits<float>::infinity() ? 1 : 0;
}

// The whole batch, packets of 16 while more than 16 rays remain, then one packet whose width
// follows the rest so few lanes idle, or one ray: shadow rays of one shading point toward one
// light are coherent, and packets let Embree traverse them together.
// Compiled for AVX2 too, picked for the CPU when the program is loaded: the packets' fixed-count
// copies and fills take one instruction per array of 8 lanes (the default 8 shadow rays' packet).
// Copies and compares only, so both versions fill the same packets. One call per batch, the
// packets inlined: the batch's context is set up, and a version picked, once.
PENUMBRA_TARGET_CLONES("avx2", "default") void occludedBatch(RTCScene scene, const ShadowRays& rays, uint8_t* blocked) {
    SpawnContext context;
    initContext(context, rays.leaving);
    for (int base = 0; base < rays.count;) {
        const int n = rays.count - base;
        if (n == 1) {
            blocked[base] = occludedRay(scene, context, rays[base]) ? 1 : 0;
            base += 1;
        } else if (n <= 4) {
            occludedPacket<4, RTCRay4>(scene, context, rays, base, n, blocked, rtcOccluded4);
            base += n;
        } else if (n <= 8) {
            occludedPacket<8, RTCRay8>(scene, context, rays, base, n, blocked, rtcOccluded8);
            base += n;
        } else {
            const int m = std::min(n, 16);
            occludedPacket<16, RTCRay16>(scene, context, rays, base, m, blocked, rtcOccluded16);
            base += m;
        }
    }
}

}  // namespace

bool Accel::occluded(const Ray& ray) const {
    SpawnContext context;
    initContext(context, ray.leaving);
    return occludedRay(impl_->rtcScene, context, ray);
}

void Accel::occluded(const ShadowRays& rays, uint8_t* blocked) const {
    DCHECK_GE(rays.count, 0);
    DCHECK_LE(rays.count, ShadowRays::kMax);
    occludedBatch(impl_->rtcScene, rays, blocked);
}

SurfaceHit Accel::surfaceHit(const Ray& ray, const HitRecord& rec) const {
    // The kind's record, built in place: the prvalue initialises `hit`, itself the return value.
    SurfaceHit hit = [&] {
        if (rec.instID == RTC_INVALID_GEOMETRY_ID) {
            DCHECK_LT(rec.geomID, impl_->geometries.size());
            countHit(impl_->kindSlots[rec.geomID]);
            return geometry(rec.geomID).surfaceHit(ray, rec);
        }
        const size_t binding = impl_->bindingIndexOf(rec.instID);
        countHit(impl_->bindingKindSlots[binding]);
        const InstanceBinding& b = *impl_->bindings[binding];
        HitRecord inSet = rec;
        inSet.instID = rec.instID - b.firstNumber;
        return b.set->surfaceHit(ray, inSet);
    }();
    hit.t = rec.t;
    hit.wo = -normalize(ray.d);
    hit.primitive = {rec.geomID, rec.primID, rec.instID};
    orientTowardViewer(hit);
    DCHECK_GE(dot(hit.ng, hit.wo), 0.0f);
    return hit;
}

uint32_t Accel::objectOf(const PrimitiveRef& primitive) const {
    if (primitive.instID == RTC_INVALID_GEOMETRY_ID) return geometry(primitive.geomID).objectOf(primitive.primID);
    const InstanceBinding& b = *impl_->bindings[impl_->bindingIndexOf(primitive.instID)];
    return b.set->objectOf(primitive.instID - b.firstNumber, primitive.geomID, primitive.primID);
}

}  // namespace penumbra
