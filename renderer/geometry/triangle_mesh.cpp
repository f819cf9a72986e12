#include "geometry/triangle_mesh.h"

#include "core/check.h"
#include "geometry/triangle.h"

namespace penumbra {

SurfaceHit TriangleMesh::surfaceHit(const Ray&, const HitRecord& rec) const {
    DCHECK_LT(rec.primID, triangleCount());
    const uint32_t* tri = &indices[3 * size_t(rec.primID)];
    const Vec3 &p0 = positions[tri[0]], &p1 = positions[tri[1]], &p2 = positions[tri[2]];
    const TrianglePoint tp = reconstructTrianglePoint(p0, p1, p2, rec.u, rec.v);
    const Mat4& m = objectFromWorld.matrix();
    const Matrix3 linear{{Vec3(m.m[0][0], m.m[0][1], m.m[0][2]), Vec3(m.m[1][0], m.m[1][1], m.m[1][2]),
                          Vec3(m.m[2][0], m.m[2][1], m.m[2][2])}};
    SurfaceHit hit(tp.p, tp.pError, normalize(cross(p1 - p0, p2 - p0)), rec.u, rec.v, p1 - p0, p2 - p0,
                   objectFromWorld.point(tp.p), linear);
    if (!normals.empty()) {
        const float b0 = 1 - rec.u - rec.v;
        const Vec3 ns = normals[tri[0]] * b0 + normals[tri[1]] * rec.u + normals[tri[2]] * rec.v;
        const float len = length(ns);
        if (len > 0) hit.ns = ns / len;
    }
    hit.material = material;
    return hit;
}

}  // namespace penumbra
