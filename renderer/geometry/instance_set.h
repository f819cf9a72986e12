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
#include "geometry/object_names.h"
#include "geometry/object_runs.h"
#include "geometry/placement.h"

namespace penumbra {

struct Prototype {
    std::string name;
    GeometryList geometries;  // no InstanceSet among them; the tracer's geometry ids index this
    Bounds3 bounds;           // of all its geometry, object space (set once it is complete)
    ObjectNames objects;      // its own objects, which every instance names after itself

    size_t primitiveCount() const;
};

class InstanceSet final : public Geometry {
  public:
    explicit InstanceSet(const Prototype& prototype) : prototype_(prototype) {}

    // `firstObject`: the scene object index of the instance's first prototype object (the others
    // follow it in the prototype's order).
    void add(const Placement& placement, uint32_t firstObject) {
        placements_.push_back(placement);
        objects_.push(firstObject);
    }
    void reserve(size_t count) { placements_.reserve(count); }
    const Prototype& prototype() const { return prototype_; }
    const Placement& placement(uint32_t instance) const { return placements_[instance]; }

    const char* kind() const override { return "instances"; }
    size_t primitiveCount() const override { return placements_.size(); }
    Representation representation() const override { return Representation::Instances; }
    size_t recordBytes() const override { return placements_.size() * sizeof(Placement) + objects_.bytes(); }
    Bounds3 bounds() const override;
    Bounds3 bounds(uint32_t instance) const { return placements_[instance].boundsToWorld(prototype_.bounds); }
    SurfaceHit surfaceHit(const Ray& ray, const HitRecord& rec) const override;
    // The instance's first object; objectOf(instance, geomID, prim) for one primitive inside it.
    uint32_t objectOf(uint32_t instance) const override { return objects_.at(instance); }
    uint32_t objectOf(uint32_t instance, uint32_t geomID, uint32_t prim) const {
        return objects_.at(instance) + prototype_.geometries[geomID]->objectOf(prim);
    }

  private:
    const Prototype& prototype_;
    std::vector<Placement> placements_;
    ObjectRuns objects_;  // each instance's first object
};

}  // namespace penumbra
