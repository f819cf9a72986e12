// BumpMap: perturbs the shading normal by the gradient of a scalar texture h (pbrt-v4 §10.5.3,
// Blinn 1978): the surface is treated as displaced to p + amount·h(p)·n, whose normal is
// n − amount·(∂h/∂s·s + ∂h/∂t·t) for an orthonormal tangent frame (s, t) built from dpdu.
// The derivatives are central differences of h in object space along s and t mapped there
// (objectFromWorld), with step kStep world units — small against any texture feature at
// sensible scales, large against float rounding of p. The perturbed normal is pulled back to
// the viewer's side if it would face away (no black speckles); ng is never changed, so ray
// offsets still use the true surface. amount = 0 leaves the hit bit for bit unchanged.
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
    std::shared_ptr<const Texture> height_;
    float amount_;
};

}  // namespace penumbra
