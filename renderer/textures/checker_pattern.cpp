// CheckerPattern: parity of the unit cell (see checker_pattern.h).
#include "textures/checker_pattern.h"

#include <cmath>

namespace penumbra {
namespace {
// ⌊x⌋ is odd? fmod is exact, and ±1 for odd ⌊x⌋ whatever the sign.
bool floorIsOdd(float x) { return std::fmod(std::floor(x), 2.0f) != 0.0f; }
}  // namespace

float CheckerPattern::value(const Vec3& p) const {
    if (!isFinite(p)) return 0.0f;
    // Odd cell sum ⇔ an odd number of odd floors.
    const bool odd = (floorIsOdd(p.x) != floorIsOdd(p.y)) != floorIsOdd(p.z);
    return odd ? 1.0f : 0.0f;
}

}  // namespace penumbra
