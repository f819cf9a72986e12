// SurfaceHit: the full shading record of a closest hit, built once per hit from the cheap
// record the acceleration structure returns (t, primitive ids, u, v, Ng). All vectors are in
// world space. `ng` is the unit geometric normal on the side the ray came from (so
// dot(ng, wo) >= 0); `ns` the unit shading normal on the same side; `frontFace` tells whether
// the ray hit the side the primitive's winding calls outside. `pError` bounds |p - p_exact|
// per axis and is what secondary rays are offset by. pObject is the point in the object's own
// space (where textures live, so they stick to the object), objectFromWorld the linear part of
// that map (for texture-space derivatives in bump mapping); dpdu, dpdv are world tangents.
// `primitive` is the primitive hit, which rays spawned here name as the one they leave.
#pragma once

#include <cstdint>

#include "geometry/ray.h"
#include "math/float_error.h"
#include "math/matrix3.h"
#include "math/vec3.h"

namespace penumbra {

struct SurfaceHit {
    SurfaceHit() = default;
    // What a geometry kind knows of a hit (Geometry::surfaceHit): n becomes both normals (a kind
    // with shading normals replaces ns). Every vector is given, so none is zero-filled first: a
    // hit record built once per ray, whose 168 bytes the default initialisation cleared (a
    // `rep stos`, a third of Accel::surfaceHit's own instructions) only for the kind to
    // overwrite them. The tracer adds t, wo and primitive; the kind, material or light.
    SurfaceHit(const Vec3& p, const Vec3& pError, const Vec3& n, float u, float v, const Vec3& dpdu, const Vec3& dpdv,
               const Vec3& pObject, const Matrix3& objectFromWorld = Matrix3())
        : p(p), pError(pError), ng(n), ns(n), dpdu(dpdu), dpdv(dpdv), pObject(pObject), objectFromWorld(objectFromWorld),
          u(u), v(v) {}

    Vec3 p;
    Vec3 pError;
    Vec3 ng;
    Vec3 ns;
    Vec3 wo;           // unit direction back toward the ray origin
    Vec3 dpdu, dpdv;
    Vec3 pObject;
    Matrix3 objectFromWorld;
    float t = 0;       // ray parameter of the hit
    float u = 0, v = 0;  // surface parameterisation of the primitive
    bool frontFace = true;
    uint32_t material = 0;  // index into RenderScene::materials
    int32_t light = -1;     // index into RenderScene::lights when the surface emits
    PrimitiveRef primitive;

    // Origin for a ray leaving this hit in direction w (on the side w points to).
    Vec3 spawnOrigin(const Vec3& w) const { return offsetRayOrigin(p, pError, ng, w); }
    // spawnOrigin's two answers, on ng's side and on the other (toward(w, ng) picks w's): for
    // the many rays of one shading point, computed once.
    OffsetOrigins spawnOrigins() const { return offsetRayOrigins(p, pError, ng); }
    // The ray leaving this hit in direction w, over (0, ∞).
    Ray spawnRay(const Vec3& w) const {
        Ray ray;
        ray.o = spawnOrigin(w);
        ray.d = w;
        ray.leaving = primitive;
        return ray;
    }
};

// Turns ng toward the viewer and ns into ng's hemisphere; frontFace remembers whether the side
// the primitive's winding calls outside faced the viewer.
inline void orientTowardViewer(SurfaceHit& hit) {
    hit.frontFace = dot(hit.ng, hit.wo) >= 0;
    if (!hit.frontFace) hit.ng = -hit.ng;
    hit.ns = faceForward(hit.ns, hit.ng);
}

}  // namespace penumbra
