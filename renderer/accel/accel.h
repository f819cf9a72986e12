// Accel: the Embree 3 device and scene for one RenderScene — the only code that sees Embree.
// It registers each of the scene's geometry sets (geometry/geometry.h) by its representation —
// native triangles, native quads, analytic user geometry, or instances of a prototype, whose
// own scene it builds once (a two-level BVH) — and knows no kind of geometry. Geometry ids are
// the sets' indices in their list (the scene's, or the prototype's for a hit in an instance).
// Intersection is two-phase: intersect() returns the cheap HitRecord Embree fills (t, ids,
// u, v); surfaceHit() has the hit's geometry build the full shading record once, for the
// closest hit. Emitter geometry (the quad lights' quads) is visible to camera and
// reflection rays but not to shadow rays: a light does not shadow itself or other lights, as
// in Cycles. Rays are in world space; t is in units of |ray.d|.
// A ray spawned at a surface (Ray::leaving set, SurfaceHit::spawnRay) starts within rounding of
// it. On triangles and quads Embree's float test can then find what is not there: the primitive
// the ray leaves, or a neighbour across a shared edge. Such a ray never meets the flat primitive
// it leaves, and meets another one only if, in exact arithmetic, the primitive's plane lies
// ahead of its origin (an Embree intersection filter; geometry/plane_crossing.h). So origins
// need no offset beyond the rounding of the hit point, and a shadow ray from a floor far from
// the origin still meets a disk 2⁻⁴ above it (tests/render/contact_shadow_test.cpp). Inside an
// instance the filter sees the ray in the prototype's object space, where Embree tested it, and
// the primitive left is named with its instance. Analytic shapes keep their own exact tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "geometry/geometry.h"
#include "geometry/ray.h"
#include "geometry/shadow_rays.h"
#include "geometry/surface_hit.h"

// The Embree scene handle, for code that traces it directly (tools/bench: bare Embree against
// the integrator on the very same scene). Declared as Embree's rtcore.h does, without it.
struct RTCSceneTy;

namespace penumbra {

// What Embree says about itself when the device is created (its verbose report, parsed).
struct EmbreeInfo {
    std::string version;       // "3.13.5"
    std::string isa;           // the instruction set it traces with: the best one both the CPU and the build support
    std::string supportedIsas; // by this CPU (as Embree names them)
    std::string compiledIsas;  // into this Embree build
    std::string build;         // compiler and build type
    std::string tasking;       // its tasking system (TBB's version)
    std::string config;        // the device configuration Penumbra passed (--embree-config)
};

class Accel {
  public:
    // Ray masks: shadow rays carry only kSurfaceMask, so emitters are invisible to them.
    static constexpr unsigned kSurfaceMask = 1u;
    static constexpr unsigned kEmitterMask = 2u;
    static constexpr unsigned kAllMask = kSurfaceMask | kEmitterMask;

    // Builds the BVH; throws Error with Embree's message if the device or build fails.
    // `embreeConfig` is passed to rtcNewDevice (e.g. "isa=avx2,threads=4"; Embree's manual).
    explicit Accel(const GeometryList& geometries, const std::string& embreeConfig = "");
    ~Accel();
    Accel(const Accel&) = delete;
    Accel& operator=(const Accel&) = delete;

    // Closest hit in (ray.tMin, ray.tMax) against all geometry, emitters included.
    bool intersect(const Ray& ray, HitRecord& hit) const;
    // Whether a non-emitting surface blocks (ray.tMin, ray.tMax); for shadow rays.
    bool occluded(const Ray& ray) const;
    // A batch of shadow rays (all samples of one light at a shading point): blocked[i] is set
    // to 1 when ray i is occluded, else 0, for i < rays.count. Traced as Embree packets; blocked
    // holds ShadowRays::kMax entries, of which those past rays.count may be written too.
    void occluded(const ShadowRays& rays, uint8_t* blocked) const;

    // The full shading record of a hit intersect() returned, built by its geometry's kind.
    SurfaceHit surfaceHit(const Ray& ray, const HitRecord& hit) const;
    // The scene object (RenderScene::objects) a hit primitive belongs to (SurfaceHit::primitive):
    // its set's own, or inside an instance the instance's object of the prototype's; kNone for
    // emitters. Only the AOVs that name objects ask.
    uint32_t objectOf(const PrimitiveRef& primitive) const;
    // Throws Error if Embree reported an error on any thread since the build (e.g. while
    // tracing); `step` names what was being done.
    void checkErrors(const char* step) const;

    // The Embree scene (RTCScene) as Accel built it, and the geometry behind an Embree geometry id.
    ::RTCSceneTy* embreeScene() const;
    const Geometry& geometry(uint32_t geomID) const;

    // The geometry kinds in the slots WorkCounters counts them in.
    struct Kind {
        std::string name;  // Geometry::kind()
        bool analytic;     // tested by our callbacks (WorkCounters::primitiveTests counts them), not inside Embree
    };
    const std::vector<Kind>& kinds() const;
    const EmbreeInfo& embreeInfo() const;

    double buildSeconds() const { return buildSeconds_; }
    // Bytes Embree holds for this scene (geometry buffers and BVH), from its memory monitor.
    size_t embreeBytes() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    double buildSeconds_ = 0;
};

}  // namespace penumbra
