// ColorRamp: maps a pattern value t to a colour by piecewise-linear interpolation between
// N ≥ 1 colours c₀ … c_{N−1} placed at equal spacing over [0,1] (cᵢ at t = i/(N−1)):
//   x = clamp(t, 0, 1)·(N − 1),  i = min(⌊x⌋, N − 2),  at(t) = (1 − (x − i))·cᵢ + (x − i)·cᵢ₊₁
// Clamped: t ≤ 0 gives c₀, t ≥ 1 gives c_{N−1} (exactly), NaN gives c₀. One colour is a
// constant. Colours are linear Rec.709 (math/color.h), so the blend is a physical mix.
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

#include "core/error.h"
#include "math/color.h"

namespace penumbra {

class ColorRamp {
  public:
    // Throws Error when `colors` is empty.
    explicit ColorRamp(std::vector<Color> colors) : colors_(std::move(colors)) {
        if (colors_.empty()) throw Error("color ramp: needs at least one colour");
    }

    Color at(float t) const {
        const int last = int(colors_.size()) - 1;
        if (last == 0 || !(t > 0.0f)) return colors_.front();  // also NaN
        if (t >= 1.0f) return colors_.back();
        const float x = t * float(last);
        const int i = std::min(int(x), last - 1);
        const float f = x - float(i);
        // (1 − f)·a + f·b rather than a + f·(b − a): exact at both ends of a segment.
        return colors_[size_t(i)] * (1.0f - f) + colors_[size_t(i + 1)] * f;
    }

    const std::vector<Color>& colors() const { return colors_; }

  private:
    std::vector<Color> colors_;
};

}  // namespace penumbra
