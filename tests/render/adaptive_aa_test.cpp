// Adaptive anti-aliasing and the error AOV: pixels take more camera samples where their
// samples disagree (edges, penumbrae) and the minimum elsewhere; the result stays
// deterministic for any thread count; error.Y is an honest standard error — compared with the
// spread of the pixel over independent seeds it is the same order (it uses the i.i.d. formula,
// so for stratified samples it may overestimate, never badly underestimate); and the Sobol'
// camera pattern converges to the same image as the stratified one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "support/render_text.h"

namespace penumbra {
namespace {

std::string defaultScene() {
    std::ifstream in(PENUMBRA_SOURCE_DIR "/scenes/default.json");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

const std::vector<std::string> kAdaptive = {"film.width=80", "film.height=60", "render.spp=4",
                                            R"(render.adaptive={"max_spp": 64, "target_error": 0.02})",
                                            R"(output.aovs=["spp","error"])"};

TEST(AdaptiveAA, MoreSamplesOnlyWhereNeeded) {
    const Rendered r = renderText(defaultScene(), kAdaptive);
    const std::vector<float>& spp = r.film->sppBuffer();
    const float lo = *std::min_element(spp.begin(), spp.end()), hi = *std::max_element(spp.begin(), spp.end());
    EXPECT_EQ(lo, 4.0f);
    EXPECT_EQ(hi, 64.0f);
    const double mean = r.stats.meanSamplesPerPixel;
    EXPECT_GT(mean, 4.0);
    EXPECT_LT(mean, 40.0);  // far fewer than max everywhere
}

TEST(AdaptiveAA, DeterministicForAnyThreadCount) {
    const Rendered one = renderText(defaultScene(), kAdaptive, 1), two = renderText(defaultScene(), kAdaptive, 2);
    EXPECT_EQ(std::memcmp(one.film->rgbBuffer().data(), two.film->rgbBuffer().data(),
                          one.film->rgbBuffer().size() * sizeof(Color)),
              0);
    EXPECT_EQ(one.film->sppBuffer(), two.film->sppBuffer());
}

TEST(ErrorAov, MatchesTheSpreadOverSeeds) {
    const std::vector<std::string> fixed = {"film.width=40", "film.height=30", "render.spp=16",
                                            R"(output.aovs=["error"])"};
    const int seeds = 24;
    std::vector<std::vector<float>> values(40 * 30);
    std::vector<float> reported;
    for (int k = 0; k < seeds; ++k) {
        std::vector<std::string> o = fixed;
        o.push_back("render.seed=" + std::to_string(k));
        const Rendered r = renderText(defaultScene(), o);
        for (size_t i = 0; i < values.size(); ++i) values[i].push_back(r.film->rgbBuffer()[i].luminance());
        if (k == 0) reported = r.film->errorBuffer();
    }
    std::vector<double> ratios;
    for (size_t i = 0; i < values.size(); ++i) {
        double mean = 0, var = 0;
        for (float v : values[i]) mean += v;
        mean /= seeds;
        for (float v : values[i]) var += (v - mean) * (v - mean);
        const double empirical = std::sqrt(var / (seeds - 1));
        if (empirical > 1e-3 && reported[i] > 0) ratios.push_back(reported[i] / empirical);
    }
    ASSERT_GT(ratios.size(), 100u);
    std::sort(ratios.begin(), ratios.end());
    const double median = ratios[ratios.size() / 2];
    EXPECT_GT(median, 0.7);  // not an underestimate
    EXPECT_LT(median, 4.0);  // and within the stratification gain of the truth
}

TEST(SobolCameraSamples, ConvergeToTheStratifiedImage) {
    const std::vector<std::string> base = {"film.width=40", "film.height=30", "render.spp=64"};
    std::vector<std::string> grid = base, sobol = base;
    grid.push_back(R"(render.camera_sampling="stratified")");
    sobol.push_back(R"(render.camera_sampling="sobol")");
    const Rendered a = renderText(defaultScene(), grid), b = renderText(defaultScene(), sobol);
    double diff = 0, total = 0;
    for (size_t i = 0; i < a.film->rgbBuffer().size(); ++i) {
        diff += std::abs(a.film->rgbBuffer()[i].g - b.film->rgbBuffer()[i].g);
        total += a.film->rgbBuffer()[i].g;
    }
    EXPECT_LT(diff / total, 0.02);
    EXPECT_FALSE(std::memcmp(a.film->rgbBuffer().data(), b.film->rgbBuffer().data(),
                             a.film->rgbBuffer().size() * sizeof(Color)) == 0);  // a different pattern
}

}  // namespace
}  // namespace penumbra
