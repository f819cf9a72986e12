// Accel: the Embree 3 device and scene for one RenderScene — the only code that sees Embree.
// Intersection is two-phase: intersect() returns the cheap HitRecord Embree fills (t, ids,
// u, v); surfaceHit() builds the full shading record once, for the closest hit, from the
// RenderScene's own data. Emitter geometry (the quad lights' quads) is visible to camera and
// reflection rays but not to shadow rays: a light does not shadow itself or other lights, as
// in Cycles. Rays are in world space; t is in units of |ray.d|.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "geometry/ray.h"
#include "geometry/surface_hit.h"
#include "scene/render_scene.h"

namespace penumbra {

struct HitRecord {
    float t = 0;
    float u = 0, v = 0;
    Vec3 ng;  // Embree's geometric normal (not normalised); analytic shapes need it back
    uint32_t geomID = ~0u;
    uint32_t primID = ~0u;
};

class Accel {
  public:
    // Builds the BVH; throws Error with Embree's message if the device or build fails.
    explicit Accel(const RenderScene& scene);
    ~Accel();
    Accel(const Accel&) = delete;
    Accel& operator=(const Accel&) = delete;

    // Closest hit in (ray.tMin, ray.tMax) against all geometry, emitters included.
    bool intersect(const Ray& ray, HitRecord& hit) const;
    // Whether a non-emitting surface blocks (ray.tMin, ray.tMax); for shadow rays.
    bool occluded(const Ray& ray) const;
    // Batched shadow rays (e.g. all samples of one light at a shading point): blocked[i]
    // is set to 1 when rays[i] is occluded, else 0. Traced as Embree packets.
    void occluded(const Ray* rays, int count, uint8_t* blocked) const;

    SurfaceHit surfaceHit(const Ray& ray, const HitRecord& hit) const;

    double buildSeconds() const { return buildSeconds_; }
    // Bytes Embree holds for this scene (geometry buffers and BVH), from its memory monitor.
    size_t embreeBytes() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    double buildSeconds_ = 0;
};

}  // namespace penumbra
