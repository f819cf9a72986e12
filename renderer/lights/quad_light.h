// QuadLight: a one-sided parallelogram emitter of constant radiance L (W·sr⁻¹·m⁻² per
// channel), emitting on the side of normalize(edgeU × edgeV). Two ways to pick shadow-ray
// targets from stratified (u, v):
//  - Area: uniform by area, pdf 1/A on the quad (r² / (A·cosθl) in solid angle); (u, v) map
//    straight to the quad's (u, v).
//  - SolidAngle: uniform in the solid angle the quad subtends (Ureña et al. 2013,
//    lights/spherical_rectangle.h), pdf 1/Ω, which removes the cos/r² variation from the
//    estimate; used for rectangles (perpendicular edges), area sampling otherwise and where
//    the subtended angle is too small for the construction.
// The quad is also Embree geometry, visible to camera and reflection rays.
#pragma once

#include "geometry/parallelogram.h"
#include "lights/light.h"

namespace penumbra {

enum class LightSampling { Area, SolidAngle };

class QuadLight final : public Light {
  public:
    QuadLight(const Parallelogram& shape, const Color& radiance, LightSampling sampling);

    bool isDelta() const override { return false; }
    void sample(const Vec3& pRef, int count, const float* u, const float* v, LightSamples& out) const override;
    bool emittingPolygon(const Vec3& p, EmitterPolygon& out) const override;
    Color emitted(const Vec3& wo) const override { return dot(wo, n_) > 0 ? radiance_ : Color(); }

    const Parallelogram& shape() const { return shape_; }
    const Color& radiance() const { return radiance_; }

  private:
    Parallelogram shape_;
    Vec3 n_;
    float area_;
    Color radiance_;
    bool solidAngle_;  // sample by solid angle (a rectangle, and asked for)
};

}  // namespace penumbra
