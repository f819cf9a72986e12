// Geometry: one set of primitives of one kind — a triangle mesh, the scene's quads, the quad
// lights' quads, every cone of the scene — that the tracer registers as one Embree geometry.
// A kind owns all of its code: how the tracer represents it (native triangles or quads read
// from the kind's own buffers, or analytic primitives through its bounds / intersect /
// occluded), and how a hit on it becomes the full shading record (surfaceHit). The tracer
// (accel/) knows those representations and nothing of the kinds: a new kind is a new class
// here (or beside its maths), never a case in accel/.
//
// Two-phase hits (pbrt's BasicIntersect → InteractionFromIntersection): the tracer returns a
// HitRecord (t, u, v, geometric normal, ids), cheap and written many times per ray; surfaceHit
// turns the closest one into a SurfaceHit once. World space; t in units of |ray.d|.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "geometry/bounds.h"
#include "geometry/object_names.h"
#include "geometry/ray.h"
#include "geometry/shape_hit.h"
#include "geometry/surface_hit.h"

namespace penumbra {

// The largest coordinate a scene may use: Embree asserts on rays whose origin has a coordinate
// beyond ±1.844e18 (its FLT_LARGE), and every hit point may become one.
constexpr float kLargestSceneCoordinate = 1.8e18f;

struct HitRecord {
    float t = 0;
    float u = 0, v = 0;
    Vec3 ng;  // the tracer's geometric normal (not normalised); analytic shapes need theirs back
    uint32_t geomID = ~0u;
    uint32_t primID = ~0u;
    // The instance hit (geometry/instance_set.h): the tracer's number for it, which it turns into
    // the index within its InstanceSet before that set sees the record; ~0u for geometry placed directly.
    uint32_t instID = ~0u;
};

enum class Representation : uint8_t { Triangles, Quads, Analytic, Instances };

// How analytic sets keep their primitives once a scene is loaded (render.shape_storage): as the
// scene gave them (Compact: a cone's two float points and radii, 36 bytes, with the solver's
// double-precision frame rebuilt per test) or expanded (that frame stored: 160 bytes, no rebuild).
// Auto expands sets of up to kExpandedShapesLimit primitives, where memory does not matter.
enum class ShapeStorage : uint8_t { Auto, Compact, Expanded };
constexpr size_t kExpandedShapesLimit = 1 << 16;

// Vertex and index buffers of a native kind, read by the tracer in place (shared, not copied)
// for as long as it lives: `indices` holds 3 (Triangles) or 4 (Quads, in Embree's order v0..v3)
// vertex numbers per primitive. Embree reads vertices with 16-byte loads, so it may touch 4
// bytes past the last one: `vertexCapacity` says how many Vec3 are allocated, and a kind's
// prepare() makes it exceed vertexCount (when it does not, the tracer takes a copy).
struct IndexedBuffers {
    const Vec3* positions = nullptr;
    size_t vertexCount = 0;
    size_t vertexCapacity = 0;
    const uint32_t* indices = nullptr;
    size_t primitiveCount = 0;
};

class Geometry {
  public:
    virtual ~Geometry() = default;

    // Plural noun for counts in the summary and --stats ("triangles", "cones").
    virtual const char* kind() const = 0;
    virtual size_t primitiveCount() const = 0;
    virtual Representation representation() const = 0;
    // Emitters (the quad lights' quads) are seen by camera and reflection rays, not by shadow
    // rays: a light never shadows itself or another light.
    virtual bool isEmitter() const { return false; }
    // Called once the scene is loaded, before the tracer sees the geometry.
    virtual void prepare(ShapeStorage storage) {}
    // Bytes of this set's own records (not the tracer's), for the memory figures.
    virtual size_t recordBytes() const = 0;
    // A box containing every primitive (empty for an empty set).
    virtual Bounds3 bounds() const = 0;

    // The shading record of a hit on primitive rec.primID: the kind builds p, pError, ng (unit,
    // on the side its winding calls outside), ns (unit), u, v, dpdu, dpdv, pObject,
    // objectFromWorld and material or light (SurfaceHit's geometric constructor). The caller
    // then adds t, wo and primitive and turns both normals toward the viewer (orientTowardViewer).
    virtual SurfaceHit surfaceHit(const Ray& ray, const HitRecord& rec) const = 0;
    // The object primitive `prim` belongs to: its index in the scene's ObjectNames (a prototype's,
    // for a set inside one), or ObjectNames::kNone for emitters. Not part of the shading record:
    // only the AOVs that name objects ask, from the hit's PrimitiveRef (Accel::objectOf).
    virtual uint32_t objectOf(uint32_t prim) const = 0;
};

// A kind the tracer intersects natively from vertex and index buffers.
class NativeGeometry : public Geometry {
  public:
    virtual IndexedBuffers buffers() const = 0;
    Bounds3 bounds() const override;
};

// A kind the tracer intersects through the kind's own maths, one primitive at a time. The
// contract of Embree's user geometry holds: intersect reports only a t in (ray.tMin, ray.tMax)
// and fills `hit` only then; nothing throws.
class AnalyticGeometry : public Geometry {
  public:
    Representation representation() const final { return Representation::Analytic; }
    Bounds3 bounds() const override;
    virtual Bounds3 bounds(uint32_t prim) const = 0;
    virtual bool intersect(uint32_t prim, const Ray& ray, ShapeHit& hit) const = 0;
    virtual bool occluded(uint32_t prim, const Ray& ray) const = 0;
};

// A scene's geometry sets, in the order the tracer registers them (the order of geometry ids).
using GeometryList = std::vector<std::unique_ptr<Geometry>>;

}  // namespace penumbra
