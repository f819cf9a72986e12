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

SurfaceHit QuadSet::surfaceHit(const Ray&, const HitRecord& rec) const {
    DCHECK_LT(rec.primID, shapes_.size());
    const Parallelogram& quad = shapes_[rec.primID];
    const Vec3 p = quad.point(rec.u, rec.v);
    // Object space is the quad's own, an offset of world space: objectFromWorld is the identity.
    SurfaceHit hit(p, quad.pointError(rec.u, rec.v), normals_[rec.primID], rec.u, rec.v, quad.edgeU, quad.edgeV,
                   p - quad.corner);
    if (emitters_)
        hit.light = int32_t(ids_[rec.primID]);
    else
        hit.material = ids_[rec.primID];
    return hit;
}

}  // namespace penumbra
