// Texture: a procedural pattern placed in an object's space. value(pObject) evaluates the
// pattern at textureFromObject(pObject) = transform · (pObject · scale); color() maps
// gain·value + bias through a ColorRamp (gain ½, bias ½ bring signed noise into [0,1]). Texture space is unitless: a marble with "scale": 2 has features half as
// large as with scale 1.
// TexturedColor is what a material holds for a colour parameter: a constant, or a texture
// that is evaluated per hit — a material with constant colours never evaluates a texture.
#pragma once

#include <memory>

#include "geometry/surface_hit.h"
#include "math/color.h"
#include "math/transform.h"
#include "textures/pattern.h"
#include "textures/ramp.h"

namespace penumbra {

class Texture {
  public:
    Texture(std::unique_ptr<Pattern> pattern, const Transform& textureFromObject, ColorRamp ramp, float rampGain = 1,
            float rampBias = 0)
        : pattern_(std::move(pattern)),
          textureFromObject_(textureFromObject),
          ramp_(std::move(ramp)),
          rampGain_(rampGain),
          rampBias_(rampBias) {}

    float value(const Vec3& pObject) const { return pattern_->value(textureFromObject_.point(pObject)); }
    bool hasGradient() const { return pattern_->hasGradient(); }
    // ∇ of value() with respect to pObject, where the pattern has a gradient: by the chain rule
    // Mᵀ·∇f(textureFromObject(pObject)), M the linear part of textureFromObject.
    Vec3 gradient(const Vec3& pObject) const {
        return textureFromObject_.vectorTransposed(pattern_->gradient(textureFromObject_.point(pObject)));
    }
    // Out of line: TexturedColor::at inlines into every material's per-hit set-up, where this
    // call, taken by textured parameters only, would otherwise cost the constant ones its
    // register saves.
    Color color(const Vec3& pObject) const;

  private:
    std::unique_ptr<Pattern> pattern_;
    Transform textureFromObject_;
    ColorRamp ramp_;
    float rampGain_, rampBias_;
};

class TexturedColor {
  public:
    TexturedColor(const Color& constant = Color(0.5f)) : constant_(constant) {}
    explicit TexturedColor(std::shared_ptr<const Texture> texture) : texture_(std::move(texture)) {}

    Color at(const SurfaceHit& hit) const { return texture_ ? texture_->color(hit.pObject) : constant_; }
    bool isBlack() const { return !texture_ && constant_.isBlack(); }
    bool isConstant() const { return !texture_; }
    const Color& constant() const { return constant_; }

  private:
    Color constant_;
    std::shared_ptr<const Texture> texture_;
};

// A scalar parameter that may be textured: the texture's ramp holds the numbers as grey
// colours, so one ramp implementation serves both.
class TexturedScalar {
  public:
    TexturedScalar(float constant = 0) : constant_(constant) {}
    explicit TexturedScalar(std::shared_ptr<const Texture> texture) : texture_(std::move(texture)) {}

    float at(const SurfaceHit& hit) const { return texture_ ? texture_->color(hit.pObject).r : constant_; }

  private:
    float constant_ = 0;  // unused when textured, but copied with the object
    std::shared_ptr<const Texture> texture_;
};

}  // namespace penumbra
