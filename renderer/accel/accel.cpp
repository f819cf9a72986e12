#include "accel/accel.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "accel/analytic_adapter.h"
#include "accel/embree_ray.h"
#include "accel/instance_adapter.h"
#include "core/check.h"
#include "core/error.h"
#include "geometry/plane_crossing.h"

namespace penumbra {

namespace {

// Embree's intersect context with the rays of the call beside it: the filter reads what ray
// `id` leaves from rays[id]. Embree hands the filter back the very context it was given, and the
// instance adapter passes it on into the prototype's scene with the ray's id.
struct SpawnContext {
    RTCIntersectContext embree;
    const Ray* rays;
};

// A native geometry's vertices and indices as Embree reads them: the filter's user data.
struct NativeBuffers {
    const Vec3* positions;
    const uint32_t* indices;
    unsigned corners;  // 3 (triangles) or 4 (quads)

    Vec3 vertex(unsigned prim, unsigned corner) const { return positions[indices[corners * size_t(prim) + corner]]; }
};

// For rays spawned at a surface: drops the hits on native (flat) primitives that exact
// arithmetic says are not there — the primitive the ray leaves, which it cannot meet again, and
// any other whose plane lies behind the origin (reachesPlaneAhead), as a neighbour across a
// shared edge does while Embree's float test, rounding relative to that neighbour's vertices,
// may still find it. The ray tested is the one traced, in the space of the scene it is traced in
// (object space inside an instance), so the plane and the origin are compared where Embree
// compared them. Analytic geometry never comes here (its callbacks run no filter): a refracted
// ray meets its own solid again.
void dropFalseHits(const RTCFilterFunctionNArguments* args) {
    const Ray* rays = reinterpret_cast<const SpawnContext*>(args->context)->rays;
    const auto* buffers = static_cast<const NativeBuffers*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const PrimitiveRef& leaving = rays[RTCRayN_id(args->ray, args->N, i)].leaving;
        if (leaving.isNone()) continue;
        const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
        if (RTCHitN_geomID(args->hit, args->N, i) == leaving.geomID && prim == leaving.primID &&
            RTCHitN_instID(args->hit, args->N, i, 0) == leaving.instID) {
            args->valid[i] = 0;
            continue;
        }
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
        if (!reachesPlaneAhead(o, d, buffers->vertex(prim, a), buffers->vertex(prim, b), buffers->vertex(prim, c)))
            args->valid[i] = 0;
    }
}

// A context for `count` rays, ray i of Embree's calls being rays[i] (RTCRay::id): it runs
// dropFalseHits when one of them was spawned at a surface.
void initContext(SpawnContext& context, const Ray* rays, int count) {
    rtcInitIntersectContext(&context.embree);
    context.rays = rays;
    for (int i = 0; i < count; ++i)
        if (!rays[i].leaving.isNone()) {
            context.embree.filter = &dropFalseHits;
            return;
        }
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

}  // namespace

struct Accel::Impl {
    RTCDevice device = nullptr;
    RTCScene rtcScene = nullptr;
    std::vector<const Geometry*> geometries;  // by Embree geometry id: the index in the list
    std::map<const Prototype*, RTCScene> prototypes;  // each instanced prototype's scene, built once
    std::vector<std::unique_ptr<InstanceBinding>> bindings;  // in instance-number order
    std::vector<std::unique_ptr<NativeBuffers>> nativeBuffers;
    uint64_t instanceCount = 0;
    std::atomic<int64_t> bytes{0};
    EmbreeErrors errors;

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
                geom = userGeometry<AnalyticAdapter>(g.primitiveCount(), const_cast<Geometry*>(&g));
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

    // The binding of the instance numbered `number`.
    const InstanceBinding& bindingOf(uint32_t number) const {
        const auto after = std::upper_bound(bindings.begin(), bindings.end(), number,
                                            [](uint32_t n, const auto& b) { return n < b->firstNumber; });
        DCHECK(after != bindings.begin());
        return **(after - 1);
    }
};

Accel::Accel(const GeometryList& geometries) : impl_(std::make_unique<Impl>()) {
    const auto start = std::chrono::steady_clock::now();
    Impl& s = *impl_;
    s.device = rtcNewDevice(nullptr);
    if (!s.device) throw Error("cannot create the Embree device (error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
    rtcSetDeviceErrorFunction(s.device, &Impl::onError, &s);
    rtcSetDeviceMemoryMonitorFunction(s.device, &Impl::onMemory, &s);
    s.rtcScene = s.newScene();
    s.geometries.reserve(geometries.size());
    for (size_t i = 0; i < geometries.size(); ++i) {
        s.geometries.push_back(geometries[i].get());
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

void Accel::checkErrors(const char* step) const { impl_->errors.check(step); }

bool Accel::intersect(const Ray& ray, HitRecord& hit) const {
    SpawnContext context;
    initContext(context, &ray, 1);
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

bool Accel::occluded(const Ray& ray) const {
    SpawnContext context;
    initContext(context, &ray, 1);
    RTCRay r;
    fillRay(ray, kSurfaceMask, r);
    rtcOccluded1(impl_->rtcScene, &context.embree, &r);
    return r.tfar == -std::numeric_limits<float>::infinity();
}

namespace {

// Traces up to N rays as one Embree packet of width N (4, 8 or 16); lanes past `count` are
// masked off by `valid`.
template <int N, typename Packet, typename Trace>
void occludedPacket(RTCScene scene, SpawnContext& context, const Ray* rays, int count, uint8_t* blocked,
                    Trace trace) {
    context.rays = rays;
    alignas(64) int valid[N];
    alignas(64) Packet packet;
    for (int i = 0; i < N; ++i) {
        valid[i] = i < count ? -1 : 0;
        const Ray& ray = rays[std::min(i, count - 1)];
        packet.org_x[i] = ray.o.x;
        packet.org_y[i] = ray.o.y;
        packet.org_z[i] = ray.o.z;
        packet.dir_x[i] = ray.d.x;
        packet.dir_y[i] = ray.d.y;
        packet.dir_z[i] = ray.d.z;
        packet.tnear[i] = ray.tMin;
        packet.tfar[i] = ray.tMax;
        packet.time[i] = 0;
        packet.mask[i] = Accel::kSurfaceMask;
        packet.id[i] = unsigned(i);
        packet.flags[i] = 0;
    }
    trace(valid, scene, &context.embree, &packet);
    for (int i = 0; i < count; ++i) blocked[i] = packet.tfar[i] == -std::numeric_limits<float>::infinity() ? 1 : 0;
}

}  // namespace

void Accel::occluded(const Ray* rays, int count, uint8_t* blocked) const {
    DCHECK_GE(count, 0);
    SpawnContext context;
    initContext(context, rays, count);
    // Shadow rays of one shading point toward one light are coherent: packets let Embree
    // traverse them together. The packet width follows the count so few lanes idle.
    RTCScene scene = impl_->rtcScene;
    for (int base = 0; base < count;) {
        const int n = count - base;
        if (n == 1) {
            blocked[base] = occluded(rays[base]) ? 1 : 0;
            base += 1;
        } else if (n <= 4) {
            occludedPacket<4, RTCRay4>(scene, context, rays + base, n, blocked + base, rtcOccluded4);
            base += n;
        } else if (n <= 8) {
            occludedPacket<8, RTCRay8>(scene, context, rays + base, n, blocked + base, rtcOccluded8);
            base += n;
        } else {
            const int m = std::min(n, 16);
            occludedPacket<16, RTCRay16>(scene, context, rays + base, m, blocked + base, rtcOccluded16);
            base += m;
        }
    }
}

SurfaceHit Accel::surfaceHit(const Ray& ray, const HitRecord& rec) const {
    SurfaceHit hit;
    hit.t = rec.t;
    hit.u = rec.u;
    hit.v = rec.v;
    hit.wo = -normalize(ray.d);
    hit.primitive = {rec.geomID, rec.primID, rec.instID};
    if (rec.instID == RTC_INVALID_GEOMETRY_ID) {
        DCHECK_LT(rec.geomID, impl_->geometries.size());
        geometry(rec.geomID).surfaceHit(ray, rec, hit);
    } else {
        const InstanceBinding& b = impl_->bindingOf(rec.instID);
        HitRecord inSet = rec;
        inSet.instID = rec.instID - b.firstNumber;
        b.set->surfaceHit(ray, inSet, hit);
    }
    orientTowardViewer(hit);
    DCHECK_GE(dot(hit.ng, hit.wo), 0.0f);
    return hit;
}

}  // namespace penumbra
