#include "geometry/quad_set.h"

#include "core/check.h"

namespace penumbra {

void QuadSet::add(const Parallelogram& shape, uint32_t id, uint32_t object) {
    shapes_.push_back(shape);
    normals_.push_back(shape.normal());
    ids_.push_back(id);
    if (!emitters_) objects_.push(object);
    for (int k = 0; k < 4; ++k) {
        indices_.push_back(uint32_t(vertices_.size()));
        vertices_.push_back(shape.vertex(k));
    }
}

void QuadSet::surfaceHit(const Ray&, const HitRecord& rec, SurfaceHit& hit) const {
    DCHECK_LT(rec.primID, shapes_.size());
    const Parallelogram& quad = shapes_[rec.primID];
    hit.p = quad.point(rec.u, rec.v);
    hit.pError = quad.pointError(rec.u, rec.v);
    hit.ng = normals_[rec.primID];
    hit.ns = hit.ng;
    hit.dpdu = quad.edgeU;
    hit.dpdv = quad.edgeV;
    hit.pObject = hit.p - quad.corner;
    if (emitters_)
        hit.light = int32_t(ids_[rec.primID]);
    else
        hit.material = ids_[rec.primID];
}

}  // namespace penumbra
