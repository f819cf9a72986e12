// CheckerPattern: the 3D checkerboard of unit cubes,
//   value(p) = (⌊x⌋ + ⌊y⌋ + ⌊z⌋) mod 2 ∈ {0, 1}
// 0 in the cell [0,1)³ and in every cell an even number of steps away, 1 in the others; a
// surface through texture space shows the usual board. No parameters: the cell size is 1 (scale
// with the texture transform) and the two values pick the ends of a colour ramp.
// Exact for every finite float (parities from fmod, no integer conversion that could overflow);
// non-finite p gives 0. Its gradient is 0 almost everywhere (a step function), so it has none:
// bump mapping with it would need a filtered (smoothed) checker.
#pragma once

#include "math/vec3.h"
#include "textures/pattern.h"

namespace penumbra {

class CheckerPattern : public Pattern {
  public:
    float value(const Vec3& p) const override;
};

}  // namespace penumbra
