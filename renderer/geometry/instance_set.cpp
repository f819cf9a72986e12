#include "geometry/instance_set.h"

#include "core/check.h"

namespace penumbra {

size_t Prototype::primitiveCount() const {
    size_t count = 0;
    for (const std::unique_ptr<Geometry>& g : geometries) count += g->primitiveCount();
    return count;
}

Bounds3 InstanceSet::bounds() const {
    Bounds3 box;
    for (uint32_t i = 0; i < placements_.size(); ++i) box = unite(box, bounds(i));
    return box;
}

SurfaceHit InstanceSet::surfaceHit(const Ray& ray, const HitRecord& rec) const {
    DCHECK_LT(rec.instID, placements_.size());
    DCHECK_LT(rec.geomID, prototype_.geometries.size());
    const Placement& placement = placements_[rec.instID];
    // The very object-space ray the tracer intersected, so the kind rebuilds the same hit.
    SurfaceHit hit = prototype_.geometries[rec.geomID]->surfaceHit(placement.objectRay(ray), rec);
    if (placement.isIdentity()) return hit;  // exact: nothing to map, no error to add
    placement.pointToWorld(hit.p, hit.pError, hit.p, hit.pError);
    hit.ng = placement.normalToWorld(hit.ng);
    hit.ns = placement.normalToWorld(hit.ns);
    hit.dpdu = placement.vectorToWorld(hit.dpdu);
    hit.dpdv = placement.vectorToWorld(hit.dpdv);
    const Matrix3 objectFromPrototype = hit.objectFromWorld;
    const Matrix3 prototypeFromWorld = placement.objectFromWorld();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const Vec3 column(prototypeFromWorld.rows[0][c], prototypeFromWorld.rows[1][c], prototypeFromWorld.rows[2][c]);
            hit.objectFromWorld.rows[r][c] = dot(objectFromPrototype.rows[r], column);
        }
    return hit;
}

}  // namespace penumbra
