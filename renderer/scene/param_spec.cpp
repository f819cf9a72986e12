#include "scene/param_spec.h"

#include <charconv>
#include <cmath>

namespace penumbra {

namespace {

// Shortest text that reads back as the same number ("0.05", "1e-06", "65536"); vectors hold
// floats, so they are printed as floats.
template <typename T>
std::string numberText(T v) {
    if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
    return std::string(buffer, end);
}

std::string vectorText(const Vec3& v) {
    return "[" + numberText(v.x) + ", " + numberText(v.y) + ", " + numberText(v.z) + "]";
}

std::string quotedList(const std::vector<std::string>& items) {
    std::string out;
    for (size_t i = 0; i < items.size(); ++i) {
        if (i > 0) out += i + 1 == items.size() ? " or " : ", ";
        out += "\"" + items[i] + "\"";
    }
    return out;
}

}  // namespace

std::string Range::describe(bool integral) const {
    const Range& r = *this;
    const bool hasLo = r.lo > -INFINITY, hasHi = r.hi < INFINITY;
    if (hasLo && hasHi) {
        if (integral && !r.loOpen && !r.hiOpen) return " " + numberText(r.lo) + "…" + numberText(r.hi);
        return std::string(" in ") + (r.loOpen ? "(" : "[") + numberText(r.lo) + ", " + numberText(r.hi) +
               (r.hiOpen ? ")" : "]");
    }
    if (hasLo) return (r.loOpen ? " > " : " ≥ ") + numberText(r.lo);
    if (hasHi) return (r.hiOpen ? " < " : " ≤ ") + numberText(r.hi);
    return "";
}

std::string Param::typeDescription() const {
    std::string t;
    switch (kind) {
        case ParamKind::Number: t = "number" + range.describe(false); break;
        case ParamKind::Integer: t = "integer" + range.describe(true); break;
        case ParamKind::Boolean: t = "boolean"; break;
        case ParamKind::String: t = "string"; break;
        case ParamKind::Choice: t = quotedList(choices); break;
        case ParamKind::Vector: t = "vector"; break;
        case ParamKind::Color: t = "colour" + range.describe(false); break;
        case ParamKind::TexturedColor: t = "colour" + range.describe(false) + " or texture"; break;
        case ParamKind::TexturedScalar: t = "number" + range.describe(false) + " or texture"; break;
        case ParamKind::Object: t = "object (`" + typeName + "`)"; break;
        case ParamKind::Custom: return typeText;
    }
    return typeText.empty() ? t : t + ", " + typeText;
}

std::string Param::defaultDescription() const {
    if (isRequired) return "**required**";
    if (!hasDefault) return defaultWords.empty() ? "none" : defaultWords;
    switch (kind) {
        case ParamKind::Number:
        case ParamKind::Integer:
        case ParamKind::TexturedScalar: return numberText(defaultNumber);
        case ParamKind::Boolean: return defaultFlag ? "true" : "false";
        case ParamKind::String:
        case ParamKind::Choice: return "\"" + defaultText + "\"";
        case ParamKind::Vector: return vectorText(defaultVector);
        case ParamKind::Color:
        case ParamKind::TexturedColor: {
            const Vec3& v = defaultVector;
            return v.x == v.y && v.y == v.z ? numberText(v.x) : vectorText(v);
        }
        case ParamKind::Object:
        case ParamKind::Custom: break;
    }
    return defaultWords;
}

std::string Param::valueDescription() const {
    switch (kind) {
        case ParamKind::TexturedColor: return "colour" + range.describe(false);
        case ParamKind::TexturedScalar: return "number" + range.describe(false);
        case ParamKind::Custom: return typeText;
        default: break;
    }
    Param plain = *this;
    plain.typeText.clear();
    return plain.typeDescription();
}

const Param* TypeSpec::find(std::string_view key) const {
    for (const Param& p : params)
        if (sameKey(p.key, key)) return &p;
    return nullptr;
}

}  // namespace penumbra
