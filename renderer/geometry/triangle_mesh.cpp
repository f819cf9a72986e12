#include "geometry/triangle_mesh.h"

#include "core/check.h"
#include "geometry/triangle.h"

namespace penumbra {

void TriangleMesh::surfaceHit(const Ray&, const HitRecord& rec, SurfaceHit& hit) const {
    DCHECK_LT(rec.primID, triangleCount());
    const uint32_t* tri = &indices[3 * size_t(rec.primID)];
    const Vec3 &p0 = positions[tri[0]], &p1 = positions[tri[1]], &p2 = positions[tri[2]];
    const TrianglePoint tp = reconstructTrianglePoint(p0, p1, p2, rec.u, rec.v);
    hit.p = tp.p;
    hit.pError = tp.pError;
    hit.ng = normalize(cross(p1 - p0, p2 - p0));
    hit.dpdu = p1 - p0;
    hit.dpdv = p2 - p0;
    hit.pObject = objectFromWorld.point(hit.p);
    const Mat4& m = objectFromWorld.matrix();
    for (int r = 0; r < 3; ++r) hit.objectFromWorld.rows[r] = {m.m[r][0], m.m[r][1], m.m[r][2]};
    hit.ns = hit.ng;
    if (!normals.empty()) {
        const float b0 = 1 - rec.u - rec.v;
        const Vec3 ns = normals[tri[0]] * b0 + normals[tri[1]] * rec.u + normals[tri[2]] * rec.v;
        const float len = length(ns);
        if (len > 0) hit.ns = ns / len;
    }
    hit.material = material;
}

}  // namespace penumbra
