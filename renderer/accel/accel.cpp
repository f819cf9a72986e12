#include "accel/accel.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "accel/shape_geometry.h"
#include "geometry/triangle.h"

namespace penumbra {

namespace {

// Ray mask bits: shadow rays carry only kMaskSurface, so emitters are invisible to them.
constexpr unsigned kMaskSurface = 1u;
constexpr unsigned kMaskEmitter = 2u;
constexpr unsigned kMaskAll = kMaskSurface | kMaskEmitter;

enum class GeomKind : uint8_t { Mesh, Quads, Emitters, Cylinders, Cones, Spheres, Disks };

struct GeomInfo {
    GeomKind kind;
    uint32_t index;  // mesh index for Mesh; unused otherwise
};

void fillRay(const Ray& ray, unsigned mask, RTCRay& r) {
    r.org_x = ray.o.x;
    r.org_y = ray.o.y;
    r.org_z = ray.o.z;
    r.dir_x = ray.d.x;
    r.dir_y = ray.d.y;
    r.dir_z = ray.d.z;
    r.tnear = ray.tMin;
    r.tfar = ray.tMax;
    r.time = 0;
    r.mask = mask;
    r.id = 0;
    r.flags = 0;
}

}  // namespace

struct Accel::Impl {
    const RenderScene& scene;
    RTCDevice device = nullptr;
    RTCScene rtcScene = nullptr;
    std::vector<GeomInfo> geoms;  // by Embree geometry id
    std::atomic<int64_t> bytes{0};
    std::string firstError;

    explicit Impl(const RenderScene& s) : scene(s) {}
    ~Impl() {
        if (rtcScene) rtcReleaseScene(rtcScene);
        if (device) rtcReleaseDevice(device);
    }

    static void onError(void* user, RTCError code, const char* message) {
        auto* self = static_cast<Impl*>(user);
        if (self->firstError.empty())
            self->firstError = "Embree error " + std::to_string(int(code)) + ": " + (message ? message : "");
    }
    static bool onMemory(void* user, ssize_t delta, bool) {
        static_cast<Impl*>(user)->bytes.fetch_add(int64_t(delta), std::memory_order_relaxed);
        return true;  // never refuse an allocation; the number is for reporting
    }
    void check(const char* step) {
        if (!firstError.empty()) throw Error(std::string("while ") + step + ": " + firstError);
    }

    void attach(RTCGeometry geom, unsigned mask, GeomInfo info) {
        rtcSetGeometryMask(geom, mask);
        rtcCommitGeometry(geom);
        const unsigned id = rtcAttachGeometry(rtcScene, geom);
        rtcReleaseGeometry(geom);
        if (geoms.size() <= id) geoms.resize(id + 1);
        geoms[id] = info;
    }

    void addMesh(const TriangleMesh& mesh, uint32_t index) {
        RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
        auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.triangleCount()));
        check("allocating mesh buffers");
        std::copy_n(&mesh.positions[0].x, 3 * mesh.positions.size(), vertices);
        std::copy(mesh.indices.begin(), mesh.indices.end(), indices);
        attach(geom, kMaskSurface, {GeomKind::Mesh, index});
    }

    template <typename Quad>
    void addQuads(const std::vector<Quad>& quads, unsigned mask, GeomKind kind) {
        if (quads.empty()) return;
        RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_QUAD);
        auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 4 * quads.size()));
        auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, 4 * sizeof(unsigned), quads.size()));
        check("allocating quad buffers");
        for (size_t q = 0; q < quads.size(); ++q)
            for (int k = 0; k < 4; ++k) {
                const Vec3 v = quads[q].shape.vertex(k);
                vertices[12 * q + 3 * k + 0] = v.x;
                vertices[12 * q + 3 * k + 1] = v.y;
                vertices[12 * q + 3 * k + 2] = v.z;
                indices[4 * q + k] = unsigned(4 * q + k);
            }
        attach(geom, mask, {kind, 0});
    }

    template <typename Shape>
    void addShapes(const ShapeSet<Shape>& set, GeomKind kind) {
        if (set.size() == 0) return;
        RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(geom, unsigned(set.size()));
        rtcSetGeometryUserData(geom, const_cast<Shape*>(set.shapes.data()));
        rtcSetGeometryBoundsFunction(geom, &ShapeGeometry<Shape>::bounds, nullptr);
        rtcSetGeometryIntersectFunction(geom, &ShapeGeometry<Shape>::intersect);
        rtcSetGeometryOccludedFunction(geom, &ShapeGeometry<Shape>::occluded);
        attach(geom, kMaskSurface, {kind, 0});
    }
};

// The full record of an analytic-shape hit, from the shape's own surface() reconstruction.
template <typename Shape>
void shapeSurfaceHit(const ShapeSet<Shape>& set, const Ray& ray, const HitRecord& rec, SurfaceHit& hit, Vec3& ns) {
    const Shape& shape = set.shapes[rec.primID];
    const ShapeSurface surface = shape.surface(ray, ShapeHit{rec.t, rec.ng, rec.u, rec.v});
    // Object space is the shape's own frame (centre at the origin, axis or normal along z).
    const FrameT<double>& frame = shape.local.frame;
    hit.pObject = Vec3(frame.toLocal(Vec3d(surface.p) - shape.local.centre));
    hit.objectFromWorld.rows[0] = Vec3(frame.s);
    hit.objectFromWorld.rows[1] = Vec3(frame.t);
    hit.objectFromWorld.rows[2] = Vec3(frame.n);
    hit.dpdu = surface.dpdu;
    hit.dpdv = surface.dpdv;
    hit.p = surface.p;
    hit.pError = surface.pError;
    hit.ng = surface.n;
    hit.u = surface.u;
    hit.v = surface.v;
    ns = surface.n;
    hit.material = set.materials[rec.primID];
}

Accel::Accel(const RenderScene& scene) : impl_(std::make_unique<Impl>(scene)) {
    const auto start = std::chrono::steady_clock::now();
    Impl& s = *impl_;
    s.device = rtcNewDevice(nullptr);
    if (!s.device) throw Error("cannot create the Embree device (error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
    rtcSetDeviceErrorFunction(s.device, &Impl::onError, &s);
    rtcSetDeviceMemoryMonitorFunction(s.device, &Impl::onMemory, &s);
    s.rtcScene = rtcNewScene(s.device);
    // ROBUST: watertight triangle and quad tests, so rays through shared edges and the light
    // quad's diagonal never slip through.
    rtcSetSceneFlags(s.rtcScene, RTC_SCENE_FLAG_ROBUST);
    s.check("creating the scene");
    for (size_t i = 0; i < scene.meshes.size(); ++i) s.addMesh(scene.meshes[i], uint32_t(i));
    s.addQuads(scene.quads, kMaskSurface, GeomKind::Quads);
    s.addQuads(scene.emitters, kMaskEmitter, GeomKind::Emitters);
    s.addShapes(scene.cylinders, GeomKind::Cylinders);
    s.addShapes(scene.cones, GeomKind::Cones);
    s.addShapes(scene.spheres, GeomKind::Spheres);
    s.addShapes(scene.disks, GeomKind::Disks);
    s.check("adding geometry");
    rtcCommitScene(s.rtcScene);
    s.check("building the BVH");
    buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Accel::~Accel() = default;

size_t Accel::embreeBytes() const { return size_t(std::max<int64_t>(0, impl_->bytes.load())); }

bool Accel::intersect(const Ray& ray, HitRecord& hit) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh;
    fillRay(ray, kMaskAll, rh.ray);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->rtcScene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    hit.t = rh.ray.tfar;
    hit.u = rh.hit.u;
    hit.v = rh.hit.v;
    hit.ng = {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z};
    hit.geomID = rh.hit.geomID;
    hit.primID = rh.hit.primID;
    return true;
}

bool Accel::occluded(const Ray& ray) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r;
    fillRay(ray, kMaskSurface, r);
    rtcOccluded1(impl_->rtcScene, &context, &r);
    return r.tfar == -std::numeric_limits<float>::infinity();
}

namespace {

// Traces up to N rays as one Embree packet of width N (4, 8 or 16); lanes past `count` are
// masked off by `valid`.
template <int N, typename Packet, typename Trace>
void occludedPacket(RTCScene scene, RTCIntersectContext& context, const Ray* rays, int count, uint8_t* blocked,
                    Trace trace) {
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
        packet.mask[i] = kMaskSurface;
        packet.id[i] = unsigned(i);
        packet.flags[i] = 0;
    }
    trace(valid, scene, &context, &packet);
    for (int i = 0; i < count; ++i) blocked[i] = packet.tfar[i] == -std::numeric_limits<float>::infinity() ? 1 : 0;
}

}  // namespace

void Accel::occluded(const Ray* rays, int count, uint8_t* blocked) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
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
    const GeomInfo& info = impl_->geoms[rec.geomID];
    const RenderScene& scene = impl_->scene;
    SurfaceHit hit;
    hit.t = rec.t;
    hit.u = rec.u;
    hit.v = rec.v;
    hit.wo = -normalize(ray.d);
    Vec3 ns;
    switch (info.kind) {
        case GeomKind::Mesh: {
            const TriangleMesh& mesh = scene.meshes[info.index];
            const uint32_t* tri = &mesh.indices[3 * size_t(rec.primID)];
            const Vec3 &p0 = mesh.positions[tri[0]], &p1 = mesh.positions[tri[1]], &p2 = mesh.positions[tri[2]];
            const TrianglePoint tp = reconstructTrianglePoint(p0, p1, p2, rec.u, rec.v);
            hit.p = tp.p;
            hit.pError = tp.pError;
            hit.ng = normalize(cross(p1 - p0, p2 - p0));
            hit.dpdu = p1 - p0;  // the barycentric parameterisation: the file has no UVs
            hit.dpdv = p2 - p0;
            hit.pObject = mesh.objectFromWorld.point(hit.p);
            const Mat4& m = mesh.objectFromWorld.matrix();
            for (int r = 0; r < 3; ++r) hit.objectFromWorld.rows[r] = {m.m[r][0], m.m[r][1], m.m[r][2]};
            if (!mesh.normals.empty()) {
                const float b0 = 1 - rec.u - rec.v;
                ns = mesh.normals[tri[0]] * b0 + mesh.normals[tri[1]] * rec.u + mesh.normals[tri[2]] * rec.v;
                const float len = length(ns);
                ns = len > 0 ? ns / len : hit.ng;
            } else {
                ns = hit.ng;
            }
            hit.material = mesh.material;
            break;
        }
        case GeomKind::Quads:
        case GeomKind::Emitters: {
            const bool emitter = info.kind == GeomKind::Emitters;
            const Parallelogram& shape = emitter ? scene.emitters[rec.primID].shape : scene.quads[rec.primID].shape;
            hit.p = shape.point(rec.u, rec.v);
            hit.pError = shape.pointError(rec.u, rec.v);
            hit.ng = shape.normal();
            hit.dpdu = shape.edgeU;
            hit.dpdv = shape.edgeV;
            hit.pObject = hit.p - shape.corner;  // the corner is the object's origin
            ns = hit.ng;
            if (emitter)
                hit.light = int32_t(scene.emitters[rec.primID].light);
            else
                hit.material = scene.quads[rec.primID].material;
            break;
        }
        case GeomKind::Cylinders: shapeSurfaceHit(scene.cylinders, ray, rec, hit, ns); break;
        case GeomKind::Cones: shapeSurfaceHit(scene.cones, ray, rec, hit, ns); break;
        case GeomKind::Spheres: shapeSurfaceHit(scene.spheres, ray, rec, hit, ns); break;
        case GeomKind::Disks: shapeSurfaceHit(scene.disks, ray, rec, hit, ns); break;
    }
    // Orient both normals toward the viewer; frontFace remembers the winding's side.
    hit.frontFace = dot(hit.ng, hit.wo) >= 0;
    if (!hit.frontFace) hit.ng = -hit.ng;
    hit.ns = faceForward(ns, hit.ng);
    return hit;
}

}  // namespace penumbra
