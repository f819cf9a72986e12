// PhongLobe: the energy-normalised Phong highlight ks·(e + 2)/(2π)·max(0, r·wi)^e about the
// mirror direction r of wo (Lafortune and Willems' "modified Phong"), reflecting only (wo and wi
// on the side of ns). The (e + 2)/(2π) factor makes the directional albedo exactly ks at normal
// incidence and less elsewhere, for every e: a shinier surface gets a smaller, brighter
// highlight, not more energy. Phong's lobe rather than Blinn's half-vector one because it is the
// seed's highlight (the light mirrored about the normal, sharpened by how closely it meets the
// viewer) and because a cosine power about a fixed axis integrates in closed form over a polygon:
// g = max(0, r·ω)^e, Arvo's double-axis moment, for integer e up to kMaxClosedFormExponent (the
// recurrence is O(e)). Sampled by cos^e α about r (pdf (e + 1)/(2π)·cos^e α).
#pragma once

#include <algorithm>
#include <cmath>

#include "materials/fresnel.h"
#include "materials/lobe.h"
#include "math/frame.h"
#include "math/polygon_moments.h"

namespace penumbra {

class PhongLobe final : public LobeOf<PhongLobe> {
  public:
    static constexpr int kMaxClosedFormExponent = 1024;

    PhongLobe(const Color& ks, float exponent, const Vec3& ns, const Vec3& wo)
        : LobeOf(LobeType::Glossy), ks_(ks), exponent_(exponent), ns_(ns), r_(reflect(wo, ns)) {}

    Color value(const Vec3& wo, const Vec3& wi) const {
        if (!reflects(wo, wi)) return {};
        const float cosAlpha = dot(r_, wi);
        if (!(cosAlpha > 0)) return {};
        return ks_ * (normalization() * std::pow(cosAlpha, exponent_));
    }
    float pdf(const Vec3& wo, const Vec3& wi) const override {
        const float cosAlpha = dot(r_, wi);
        if (!reflects(wo, wi) || !(cosAlpha > 0)) return 0.0f;
        return float((exponent_ + 1) / (2 * M_PI)) * std::pow(cosAlpha, exponent_);
    }
    bool sample(const Vec3& wo, float u1, float u2, Vec3& wi) const override {
        const float cosAlpha = std::pow(u1, 1 / (exponent_ + 1));
        const float sinAlpha = std::sqrt(std::max(0.0f, 1 - cosAlpha * cosAlpha));
        const float phi = float(2 * M_PI) * u2;
        wi = Frame::fromNormal(r_).fromLocal({sinAlpha * std::cos(phi), sinAlpha * std::sin(phi), cosAlpha});
        return reflects(wo, wi);
    }

    Color scale() const override { return ks_ * normalization(); }
    bool polygonIntegral(const Vec3& p, const Vec3d* vertices, int count, double& integral) const override {
        if (exponent_ != std::floor(exponent_) || exponent_ > kMaxClosedFormExponent) return false;
        integral = polygonPhongMoment(Vec3d(p), Vec3d(ns_), normalize(Vec3d(r_)), int(exponent_), vertices, count);
        return true;
    }

    float exponent() const { return exponent_; }

  private:
    bool reflects(const Vec3& wo, const Vec3& wi) const { return dot(ns_, wi) > 0 && dot(ns_, wo) > 0; }
    float normalization() const { return float((exponent_ + 2) / (2 * M_PI)); }

    Color ks_;
    float exponent_;
    Vec3 ns_;
    Vec3 r_;  // the mirror direction of wo
};

}  // namespace penumbra
