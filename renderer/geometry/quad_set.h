// QuadSet: parallelograms as native Embree quads (vertices c, c + eu, c + eu + ev, c + ev, which
// give back exactly Parallelogram's (u, v)). Either surfaces, each with its material, or the
// emitting faces of quad lights, each with the index of its light (RenderScene::lights); an
// emitter set is hidden from shadow rays (Geometry::isEmitter). Object space is the quad's own,
// with the corner as origin; the outside is the side of edge_u × edge_v.
#pragma once

#include <vector>

#include "geometry/geometry.h"
#include "geometry/object_runs.h"
#include "geometry/parallelogram.h"

namespace penumbra {

class QuadSet final : public NativeGeometry {
  public:
    explicit QuadSet(bool emitters) : emitters_(emitters) {}

    // `id`: the material of a surface, or the light of an emitter; `object`: a surface's object
    // (ignored for an emitter, which is none).
    void add(const Parallelogram& shape, uint32_t id, uint32_t object = ObjectNames::kNone);
    const Parallelogram& shape(uint32_t prim) const { return shapes_[prim]; }

    const char* kind() const override { return emitters_ ? "light quads" : "quads"; }
    size_t primitiveCount() const override { return shapes_.size(); }
    Representation representation() const override { return Representation::Quads; }
    size_t recordBytes() const override {
        return shapes_.size() * (sizeof(Parallelogram) + sizeof(uint32_t)) + vertices_.size() * sizeof(Vec3) +
               normals_.size() * sizeof(Vec3) + indices_.size() * sizeof(uint32_t) + objects_.bytes();
    }
    bool isEmitter() const override { return emitters_; }
    void prepare(ShapeStorage) override { vertices_.reserve(vertices_.size() + 1); }  // IndexedBuffers' padding
    IndexedBuffers buffers() const override {
        return {vertices_.data(), vertices_.size(), vertices_.capacity(), indices_.data(), shapes_.size()};
    }
    SurfaceHit surfaceHit(const Ray& ray, const HitRecord& rec) const override;
    uint32_t objectOf(uint32_t prim) const override { return emitters_ ? ObjectNames::kNone : objects_.at(prim); }

  private:
    bool emitters_;
    std::vector<Parallelogram> shapes_;
    std::vector<Vec3> normals_;  // shapes_[i].normal(), kept: a cross product, a root and a division per hit otherwise
    std::vector<uint32_t> ids_;
    ObjectRuns objects_;  // surfaces only
    std::vector<Vec3> vertices_;     // four per quad, in Embree's order
    std::vector<uint32_t> indices_;  // 0, 1, 2, …: every quad has its own vertices
};

}  // namespace penumbra
