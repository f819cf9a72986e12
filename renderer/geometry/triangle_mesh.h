// TriangleMesh: one triangle mesh in world space, native Embree triangles. Vertex normals, when
// the file has them, give the shading normal (barycentric blend, normalised); otherwise shading
// is flat. Object space, where textures live, is the mesh file's own (objectFromWorld is the
// inverse of the scene's placement). The positions are read in place, by the tracer too: from
// the mesh file's mapping where a binary PLY's rows allow (vertex_array.h), else from a vector.
// The hit's (u, v) are the barycentrics of p1 and p2, and dpdu = p1 − p0, dpdv = p2 − p0 (the
// file has no UVs); the outside is the side from which the vertices turn counter-clockwise.
#pragma once

#include <vector>

#include "geometry/geometry.h"
#include "geometry/vertex_array.h"
#include "math/transform.h"

namespace penumbra {

class TriangleMesh final : public NativeGeometry {
  public:
    Transform objectFromWorld;
    VertexArray positions;          // world space
    std::vector<Vec3> normals;      // per vertex, empty when the file has none
    std::vector<uint32_t> indices;  // three per triangle
    uint32_t material = 0;
    uint32_t object = ObjectNames::kNone;  // a mesh is one object

    size_t triangleCount() const { return indices.size() / 3; }

    const char* kind() const override { return "triangles"; }
    size_t primitiveCount() const override { return triangleCount(); }
    Representation representation() const override { return Representation::Triangles; }
    size_t recordBytes() const override {
        return positions.bytes() + normals.size() * sizeof(Vec3) + indices.size() * sizeof(uint32_t);
    }
    void prepare(ShapeStorage) override { positions.padForEmbree(); }  // IndexedBuffers' padding
    IndexedBuffers buffers() const override {
        return {positions.data(), positions.size(), positions.capacity(), indices.data(), triangleCount()};
    }
    SurfaceHit surfaceHit(const Ray& ray, const HitRecord& rec) const override;
    uint32_t objectOf(uint32_t) const override { return object; }
};

}  // namespace penumbra
