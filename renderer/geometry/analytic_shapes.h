// AnalyticShapes<Shape>: every primitive of one analytic shape type (cylinder.h, cone.h,
// sphere.h, disk.h, or any type with the same members) in one compact array, traced as Embree
// user geometry through the shape's own pure maths. A Shape provides kKind (the plural noun for
// counts), `local` (its ShapeFrame), bounds(), intersect(ray, ShapeHit&), occluded(ray) and
// surface(ray, ShapeHit), and is validated by its parser before it is added. A Shape may also
// offer `Compact`, the parameters as the scene gave them with `Shape expand() const`: the set
// stores those, and replaces them by the expanded shapes unless it is large (ShapeStorage) — both
// forms give bit-identical answers, since expand() is the very computation make() does.
// Object space, where textures live, is the shape's own frame: the centre at the origin, z along
// the axis (cylinder, cone) or normal (disk), the world axes for the sphere.
#pragma once

#include <type_traits>
#include <vector>

#include "core/check.h"
#include "geometry/geometry.h"
#include "geometry/object_runs.h"
#include "math/frame.h"

namespace penumbra {

// The record a set stores for Shape: its Compact when it has one, else the Shape itself.
template <typename Shape, typename = void>
struct RecordOf {
    using type = Shape;
    static const Shape& expand(const Shape& s) { return s; }
};
template <typename Shape>
struct RecordOf<Shape, std::void_t<typename Shape::Compact>> {
    using type = typename Shape::Compact;
    static Shape expand(const type& c) { return c.expand(); }
};

template <typename Shape>
class AnalyticShapes final : public AnalyticGeometry {
  public:
    using Record = typename RecordOf<Shape>::type;
    static constexpr bool kHasCompactForm = !std::is_same_v<Record, Shape>;

    void add(const Record& record, uint32_t material, uint32_t object) {
        records_.push_back(record);
        materials_.push_back(material);
        objects_.push(object);
    }
    void reserve(size_t count) {
        records_.reserve(count);
        materials_.reserve(count);
    }
    // Primitive i in the solver's form.
    Shape shape(uint32_t prim) const { return expanded_.empty() ? RecordOf<Shape>::expand(records_[prim]) : expanded_[prim]; }
    bool isExpanded() const { return !kHasCompactForm || !expanded_.empty(); }

    void prepare(ShapeStorage storage) override {
        if (!kHasCompactForm) return;
        const bool expand = storage == ShapeStorage::Expanded ||
                            (storage == ShapeStorage::Auto && records_.size() <= kExpandedShapesLimit);
        if (!expand) return;
        expanded_.reserve(records_.size());
        for (const Record& r : records_) expanded_.push_back(RecordOf<Shape>::expand(r));
        records_ = {};  // the expansion is all a query needs now
    }
    size_t recordBytes() const override {
        return records_.size() * sizeof(Record) + expanded_.size() * sizeof(Shape) + materials_.size() * sizeof(uint32_t) +
               objects_.bytes();
    }

    const char* kind() const override { return Shape::kKind; }
    size_t primitiveCount() const override { return materials_.size(); }
    Bounds3 bounds(uint32_t prim) const override { return with(prim, [](const Shape& s) { return s.bounds(); }); }
    bool intersect(uint32_t prim, const Ray& ray, ShapeHit& hit) const override {
        return with(prim, [&](const Shape& s) { return s.intersect(ray, hit); });
    }
    bool occluded(uint32_t prim, const Ray& ray) const override {
        return with(prim, [&](const Shape& s) { return s.occluded(ray); });
    }

    SurfaceHit surfaceHit(const Ray& ray, const HitRecord& rec) const override {
        DCHECK_LT(rec.primID, materials_.size());
        const Shape shape = this->shape(rec.primID);
        const ShapeSurface surface = shape.surface(ray, ShapeHit{rec.t, rec.ng, rec.u, rec.v});
        const FrameT<double>& frame = shape.local.frame;
        SurfaceHit hit(surface.p, surface.pError, surface.n, surface.u, surface.v, surface.dpdu, surface.dpdv,
                       Vec3(frame.toLocal(Vec3d(surface.p) - shape.local.centre)),
                       Matrix3{{Vec3(frame.s), Vec3(frame.t), Vec3(frame.n)}});
        hit.material = materials_[rec.primID];
        return hit;
    }
    uint32_t objectOf(uint32_t prim) const override { return objects_.at(prim); }

  private:
    // Calls f on primitive prim: the stored expansion, or one made for this call.
    template <typename F>
    decltype(auto) with(uint32_t prim, F f) const {
        if (!expanded_.empty()) return f(expanded_[prim]);
        if constexpr (kHasCompactForm)
            return f(records_[prim].expand());
        else
            return f(records_[prim]);
    }

    std::vector<Record> records_;
    std::vector<Shape> expanded_;  // when kept (ShapeStorage)
    std::vector<uint32_t> materials_;
    ObjectRuns objects_;
};

}  // namespace penumbra
