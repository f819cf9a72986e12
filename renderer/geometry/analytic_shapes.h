// AnalyticShapes<Shape>: every primitive of one analytic shape type (cylinder.h, cone.h,
// sphere.h, disk.h, or any type with the same members) in one compact array, traced as Embree
// user geometry through the shape's own pure maths. A Shape provides kKind (the plural noun for
// counts), `local` (its ShapeFrame), bounds(), intersect(ray, ShapeHit&), occluded(ray) and
// surface(ray, ShapeHit), and is validated by its parser before it is added.
// Object space, where textures live, is the shape's own frame: the centre at the origin, z along
// the axis (cylinder, cone) or normal (disk), the world axes for the sphere.
#pragma once

#include <vector>

#include "core/check.h"
#include "geometry/geometry.h"
#include "math/frame.h"

namespace penumbra {

template <typename Shape>
class AnalyticShapes final : public AnalyticGeometry {
  public:
    void add(const Shape& shape, uint32_t material) {
        shapes_.push_back(shape);
        materials_.push_back(material);
    }
    const std::vector<Shape>& shapes() const { return shapes_; }

    const char* kind() const override { return Shape::kKind; }
    size_t primitiveCount() const override { return shapes_.size(); }
    Bounds3 bounds(uint32_t prim) const override { return shapes_[prim].bounds(); }
    bool intersect(uint32_t prim, const Ray& ray, ShapeHit& hit) const override {
        return shapes_[prim].intersect(ray, hit);
    }
    bool occluded(uint32_t prim, const Ray& ray) const override { return shapes_[prim].occluded(ray); }

    void surfaceHit(const Ray& ray, const HitRecord& rec, SurfaceHit& hit) const override {
        DCHECK_LT(rec.primID, shapes_.size());
        const Shape& shape = shapes_[rec.primID];
        const ShapeSurface surface = shape.surface(ray, ShapeHit{rec.t, rec.ng, rec.u, rec.v});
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
        hit.ns = surface.n;
        hit.u = surface.u;
        hit.v = surface.v;
        hit.material = materials_[rec.primID];
    }

  private:
    std::vector<Shape> shapes_;
    std::vector<uint32_t> materials_;
};

}  // namespace penumbra
