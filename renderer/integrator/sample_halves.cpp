#include "integrator/sample_halves.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace penumbra {

double SampleHalves::estimatedRelMse() const {
    CHECK(end >= 2 && end % 2 == 0);
    const double perHalf = double(end / 2);
    double total = 0;
    for (size_t i = 0; i + 1 < sums.size(); i += 2)
        for (int ch = 0; ch < 3; ++ch) {
            const double a = sums[i][ch] / perHalf, b = sums[i + 1][ch] / perHalf, mean = 0.5 * (a + b);
            // (a − b)² = 2·Var(half): a quarter of it is Var((a + b)/2).
            total += 0.25 * (a - b) * (a - b) / (mean * mean + 0.01);
        }
    return sums.empty() ? 0 : total / (1.5 * double(sums.size()));
}

FilmPixel continuePixel(const FilmPixel& earlier, int earlierSpp, const FilmPixel& round, const Color* halfSums) {
    const float n0 = float(earlierSpp), n1 = round.spp, n = n0 + n1;
    const float w0 = n0 / n, w1 = n1 / n;
    FilmPixel px;
    px.rgb = (halfSums[0] + halfSums[1]) / n;
    px.alpha = w0 * earlier.alpha + w1 * round.alpha;
    px.depth = std::min(earlier.depth, round.depth);
    px.normal = w0 * earlier.normal + w1 * round.normal;
    if (lengthSquared(px.normal) > 0) px.normal = normalize(px.normal);
    px.albedo = w0 * earlier.albedo + w1 * round.albedo;
    px.samples = w0 * earlier.samples + w1 * round.samples;
    px.spp = n;
    px.error = std::sqrt(w0 * w0 * earlier.error * earlier.error + w1 * w1 * round.error * round.error);
    px.cost = earlier.cost + round.cost;
    return px;
}

}  // namespace penumbra
