// Checks of analytic-shape parameters for the scene loader. Each returns an empty string when
// the value is acceptable, else one sentence that names the field (as the scene file spells it),
// says what is required and shows what was given, e.g.
//   "radius must be a positive finite number, got -1".
// Magnitudes are capped at kMaxShapeMagnitude so that squares of local coordinates stay finite
// in float.
#pragma once

#include <string>

#include "math/vec3.h"

namespace penumbra {

constexpr float kMaxShapeMagnitude = 1e18f;

std::string checkShapePoint(const char* field, const Vec3& p);               // finite, |p_i| <= max
std::string checkShapeDirection(const char* field, const Vec3& v);           // finite, non-zero
std::string checkShapeRadius(const char* field, float r, bool zeroAllowed);  // finite, > 0 (or >= 0)
std::string checkDistinctPoints(const char* fieldA, const char* fieldB, const Vec3& a, const Vec3& b);

}  // namespace penumbra
