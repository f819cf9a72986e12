// Prototype and InstanceSet: instancing. A prototype is a named group of geometry sets (any
// kinds, with their materials) in its own object space, traced once as a scene of its own; an
// instance set places one prototype many times (Placement each), so a forest of 10⁵ trees costs
// one tree plus 84 bytes a tree. The tracer (accel/) numbers every instance of the scene and
// sends a ray that reaches an instance's box into the prototype in object space; the hit
// record then names the instance (HitRecord::instID, here the instance's index in its set), the
// prototype's geometry set (geomID, its index in Prototype::geometries) and primitive.
// Textures stay in the prototype's object space: the prototype's kind fills the shading record
// in object space and the placement maps it to world space (pObject unchanged).
// Instances are one level deep: a prototype holds no instances.
#pragma once

#include <string>
#include <vector>

#include "geometry/geometry.h"
#include "geometry/placement.h"

namespace penumbra {

struct Prototype {
    std::string name;
    GeometryList geometries;  // no InstanceSet among them; the tracer's geometry ids index this
    Bounds3 bounds;           // of all its geometry, object space (set once it is complete)

    size_t primitiveCount() const;
};

class InstanceSet final : public Geometry {
  public:
    explicit InstanceSet(const Prototype& prototype) : prototype_(prototype) {}

    void add(const Placement& placement) { placements_.push_back(placement); }
    void reserve(size_t count) { placements_.reserve(count); }
    const Prototype& prototype() const { return prototype_; }
    const Placement& placement(uint32_t instance) const { return placements_[instance]; }

    const char* kind() const override { return "instances"; }
    size_t primitiveCount() const override { return placements_.size(); }
    Representation representation() const override { return Representation::Instances; }
    size_t recordBytes() const override { return placements_.size() * sizeof(Placement); }
    Bounds3 bounds() const override;
    Bounds3 bounds(uint32_t instance) const { return placements_[instance].boundsToWorld(prototype_.bounds); }
    void surfaceHit(const Ray& ray, const HitRecord& rec, SurfaceHit& hit) const override;

  private:
    const Prototype& prototype_;
    std::vector<Placement> placements_;
};

}  // namespace penumbra
