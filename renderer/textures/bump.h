// BumpMap: perturbs the shading normal by the gradient of a scalar texture h (pbrt-v4 §10.5.3,
// Blinn 1978): the surface is treated as displaced to p + amount·h(p)·n, whose normal is
// n − amount·∇ₛh, ∇ₛh the part of h's world-space gradient along the surface (∇h − n·(n·∇h)).
// Where the texture's pattern has an analytic gradient (textures/pattern.h), ∇h is that gradient
// taken back to world space through the texture's and the object's maps (objectFromWorldᵀ ·
// textureFromObjectᵀ · ∇f); otherwise ∇ₛh comes from central differences of h along an
// orthonormal tangent frame (s, t) built from dpdu, with step kStep world units — small against
// any texture feature at sensible scales, large against float rounding of p. The perturbed
// normal is pulled back to the viewer's side if it would face away (no black speckles); ng is
// never changed, so ray offsets still use the true surface. amount = 0 leaves the hit bit for
// bit unchanged.
#pragma once

#include <cmath>
#include <memory>

#include "geometry/surface_hit.h"
#include "math/frame.h"

namespace penumbra {

class Texture;

class BumpMap {
  public:
    static constexpr float kStep = 1e-3f;

    BumpMap(std::shared_ptr<const Texture> height, float amount) : height_(std::move(height)), amount_(amount) {}
    void apply(SurfaceHit& hit) const;

  private:
    // ∇ₛh at the hit, world space: from the pattern's gradient, or by central differences.
    Vec3 surfaceGradient(const SurfaceHit& hit) const;
    Vec3 surfaceGradientByDifferences(const SurfaceHit& hit) const;

    std::shared_ptr<const Texture> height_;
    float amount_;
};

}  // namespace penumbra
