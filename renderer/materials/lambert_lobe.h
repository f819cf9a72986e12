// LambertLobe: the ideal diffuse reflector of albedo kd: f = kd/π on the side of the shading
// normal ns that wo lies on, 0 elsewhere. Sampled by the cosine-weighted hemisphere about ns
// (pdf cos θ/π). Its closed form is Lambert's: g = 1, so the integral over a polygon is its
// projected solid angle.
#pragma once

#include <cmath>

#include "materials/lobe.h"
#include "math/frame.h"
#include "math/polygon_moments.h"

namespace penumbra {

class LambertLobe final : public LobeOf<LambertLobe> {
  public:
    LambertLobe(const Color& kd, const Vec3& ns) : LobeOf(LobeType::Diffuse), kd_(kd), ns_(ns) {}

    // Written so that everything but dot(ns, wi) is unconditional and loop-invariant in a batch.
    Color value(const Vec3& wo, const Vec3& wi) const {
        const Color f = kd_ * float(1.0 / M_PI);
        const bool seen = dot(ns_, wo) > 0;
        return seen && dot(ns_, wi) > 0 ? f : Color();
    }
    float pdf(const Vec3& wo, const Vec3& wi) const override {
        return reflects(wo, wi) ? dot(ns_, wi) * float(1.0 / M_PI) : 0.0f;
    }
    bool sample(const Vec3& wo, float u1, float u2, Vec3& wi) const override {
        // Malley: uniform on the disk, lifted to the hemisphere.
        const float r = std::sqrt(u1), phi = float(2 * M_PI) * u2;
        const Vec3 local(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1 - u1)));
        wi = Frame::fromNormal(ns_).fromLocal(local);
        return reflects(wo, wi);
    }

    Color scale() const override { return kd_ * float(1.0 / M_PI); }
    bool polygonIntegral(const Vec3& p, const Vec3d* vertices, int count, double& integral) const override {
        integral = polygonProjectedSolidAngle(Vec3d(p), Vec3d(ns_), vertices, count);
        return true;
    }

    const Color& albedo() const { return kd_; }

  private:
    bool reflects(const Vec3& wo, const Vec3& wi) const { return dot(ns_, wi) > 0 && dot(ns_, wo) > 0; }

    Color kd_;
    Vec3 ns_;
};

}  // namespace penumbra
