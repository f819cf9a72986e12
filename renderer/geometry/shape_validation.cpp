#include "geometry/shape_validation.h"

#include <cmath>
#include <sstream>

namespace penumbra {

namespace {

std::string format(float x) {
    std::ostringstream s;
    s << x;
    return s.str();
}

std::string format(const Vec3& v) { return "(" + format(v.x) + ", " + format(v.y) + ", " + format(v.z) + ")"; }

}  // namespace

std::string checkShapePoint(const char* field, const Vec3& p) {
    if (!isFinite(p)) return std::string(field) + " must be a finite point, got " + format(p);
    if (maxComponent(abs(p)) > kMaxShapeMagnitude)
        return std::string(field) + " must lie within ±" + format(kMaxShapeMagnitude) + " of the origin, got " +
               format(p);
    return {};
}

std::string checkShapeDirection(const char* field, const Vec3& v) {
    if (!isFinite(v) || maxComponent(abs(v)) == 0)
        return std::string(field) + " must be a non-zero finite vector, got " + format(v);
    return {};
}

std::string checkShapeRadius(const char* field, float r, bool zeroAllowed) {
    const bool ok = std::isfinite(r) && (zeroAllowed ? r >= 0 : r > 0);
    if (!ok)
        return std::string(field) +
               (zeroAllowed ? " must be a finite number >= 0, got " : " must be a positive finite number, got ") +
               format(r);
    if (r > kMaxShapeMagnitude)
        return std::string(field) + " must be at most " + format(kMaxShapeMagnitude) + ", got " + format(r);
    return {};
}

std::string checkDistinctPoints(const char* fieldA, const char* fieldB, const Vec3& a, const Vec3& b) {
    if (a == b) return std::string(fieldA) + " and " + fieldB + " must differ, both are " + format(a);
    return {};
}

}  // namespace penumbra
