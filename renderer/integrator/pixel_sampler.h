// Camera sample positions inside a pixel: spp is laid out as an nx × ny grid of strata
// (nx = ⌊√spp⌋, ny = ⌈spp / nx⌉, so the count used is nx·ny ≥ spp — 16 → 4×4, 8 → 2×4,
// 10 → 3×4) with one uniformly jittered sample per stratum; the box filter then weights all
// samples of the pixel equally.
#pragma once

#include <algorithm>
#include <cmath>

namespace penumbra {

struct StratumGrid {
    int nx = 1, ny = 1;
    int count() const { return nx * ny; }

    static StratumGrid forSpp(int spp) {
        spp = std::max(spp, 1);
        const int nx = std::max(1, int(std::floor(std::sqrt(double(spp)))));
        return {nx, (spp + nx - 1) / nx};
    }
    // Offset in [0,1)² within the pixel of sample s with jitter (jx, jy) ∈ [0,1)².
    void position(int s, float jx, float jy, float& ox, float& oy) const {
        ox = (float(s % nx) + jx) / float(nx);
        oy = (float(s / nx) + jy) / float(ny);
    }
};

}  // namespace penumbra
