#include "textures/texture.h"

namespace penumbra {

Color Texture::color(const Vec3& pObject) const { return ramp_.at(rampGain_ * value(pObject) + rampBias_); }

}  // namespace penumbra
