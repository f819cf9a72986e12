// Color: linear Rec.709 RGB triple, scene-referred (no clamping). Radiance in W·sr⁻¹·m⁻²
// per channel, reflectances in [0,1]; the meaning is the variable's, not the type's.
#pragma once

#include <algorithm>
#include <cmath>

namespace penumbra {

struct Color {
    float r = 0, g = 0, b = 0;

    constexpr Color() = default;
    constexpr Color(float r_, float g_, float b_) : r(r_), g(g_), b(b_) {}
    constexpr explicit Color(float v) : r(v), g(v), b(v) {}

    constexpr float operator[](int i) const { return i == 0 ? r : (i == 1 ? g : b); }
    constexpr Color operator+(const Color& o) const { return {r + o.r, g + o.g, b + o.b}; }
    constexpr Color operator-(const Color& o) const { return {r - o.r, g - o.g, b - o.b}; }
    constexpr Color operator*(const Color& o) const { return {r * o.r, g * o.g, b * o.b}; }
    constexpr Color operator*(float s) const { return {r * s, g * s, b * s}; }
    constexpr Color operator/(float s) const { return {r / s, g / s, b / s}; }
    constexpr Color& operator+=(const Color& o) { r += o.r; g += o.g; b += o.b; return *this; }
    constexpr Color& operator*=(float s) { r *= s; g *= s; b *= s; return *this; }
    constexpr bool operator==(const Color& o) const { return r == o.r && g == o.g && b == o.b; }

    constexpr bool isBlack() const { return r == 0 && g == 0 && b == 0; }
    bool isFinite() const { return std::isfinite(r) && std::isfinite(g) && std::isfinite(b); }
    constexpr float maxComponent() const { return std::max(r, std::max(g, b)); }
    // Rec.709 luminance weights.
    constexpr float luminance() const { return 0.2126f * r + 0.7152f * g + 0.0722f * b; }
};

constexpr Color operator*(float s, const Color& c) { return c * s; }
constexpr Color min(const Color& a, const Color& b) { return {std::min(a.r, b.r), std::min(a.g, b.g), std::min(a.b, b.b)}; }
constexpr Color max(const Color& a, const Color& b) { return {std::max(a.r, b.r), std::max(a.g, b.g), std::max(a.b, b.b)}; }

}  // namespace penumbra
