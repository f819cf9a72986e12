// PointLight: isotropic point emitter of intensity I (W·sr⁻¹ per channel) at `position`;
// irradiance on a surface at distance r facing it at angle θ is I·cosθ / r².
#pragma once

#include "lights/light.h"

namespace penumbra {

class PointLight final : public Light {
  public:
    PointLight(const Vec3& position, const Color& intensity) : position_(position), intensity_(intensity) {}

    bool isDelta() const override { return true; }
    void sample(const Vec3& pRef, int count, const float*, const float*, LightSamples& out) const override {
        const LightSample s = sampleDelta(pRef);
        for (int i = 0; i < count; ++i) out.set(i, s);
    }
    LightSample sampleDelta(const Vec3& pRef) const override {
        const Vec3 d = position_ - pRef;
        const float r2 = lengthSquared(d);
        const Color Li = intensity_ / r2;
        return {position_, d / std::sqrt(r2), Li, Li};
    }
    Color emitted(const Vec3&) const override { return {}; }

  private:
    Vec3 position_;
    Color intensity_;
};

}  // namespace penumbra
