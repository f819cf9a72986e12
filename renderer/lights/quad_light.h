// QuadLight: a one-sided parallelogram emitter of constant radiance L (W·sr⁻¹·m⁻² per
// channel), emitting on the side of normalize(edgeU × edgeV). Sampled uniformly by area
// (pdf 1/A on the quad, converted to solid angle: r² / (A·cosθl)); the 2D sample (u, v) maps
// straight to the quad's (u, v), so stratified (u, v) give stratified points on the light.
// The quad is also Embree geometry, visible to camera rays.
#pragma once

#include "geometry/parallelogram.h"
#include "lights/light.h"

namespace penumbra {

class QuadLight final : public Light {
  public:
    QuadLight(const Parallelogram& shape, const Color& radiance)
        : shape_(shape), n_(shape.normal()), area_(shape.area()), radiance_(radiance) {}

    bool isDelta() const override { return false; }
    LightSample sample(const Vec3& pRef, float u, float v) const override {
        const Vec3 pLight = shape_.point(u, v);
        const Vec3 d = pLight - pRef;
        const float r2 = lengthSquared(d);
        const Vec3 wi = d / std::sqrt(r2);
        const float cosLight = -dot(wi, n_);
        if (!(cosLight > 0)) return {pLight, wi, Color(), Color()};
        return {pLight, wi, radiance_, radiance_ * (area_ * cosLight / r2)};
    }
    Color emitted(const Vec3& wo) const override { return dot(wo, n_) > 0 ? radiance_ : Color(); }

    const Parallelogram& shape() const { return shape_; }
    const Color& radiance() const { return radiance_; }

  private:
    Parallelogram shape_;
    Vec3 n_;
    float area_;
    Color radiance_;
};

}  // namespace penumbra
