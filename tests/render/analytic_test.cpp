// Rendered pixels against closed-form radiometry, with a tolerance derived from the noise:
// a matte floor (albedo ρ) under a quad light must show ρ/π·E with E from Lambert's polygon
// formula, and under a point light ρ/π·I·cosθ/r²; a plastic floor adds the Phong lobe's
// ks·(e + 2)/(2π)·L times Arvo's moment of the light polygon about the mirror direction —
// sampled lobe against closed form, two independent computations. The scene is rendered with K independent
// seeds; per pixel, the mean over seeds is compared with the reference pixel average
// (16×16 quadrature over the pixel, its own error estimated by the 8×8 rule) using Student's
// t with K−1 degrees of freedom. |t| < 6.5 per pixel has a false-alarm rate of about 3e-7,
// so ~1e-4 for the whole image; a missing cosine, a wrong 1/π or a wrong pdf moves whole
// images by far more than that.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "math/polygon_moments.h"
#include "support/render_text.h"

namespace penumbra {
namespace {

constexpr int kSeeds = 32;
constexpr int kSize = 16;
constexpr double kMaxT = 6.5;

// A camera 1 unit above the floor looking straight down: it sees only the floor.
const char* kFloorScene = R"({
  "film": {"width": 16, "height": 16},
  "camera": {"position": [0.3, 1, 0.4], "look_at": [0.3, 0, 0.4], "up": [0, 0, 1], "vfov": 60},
  "render": {"spp": 16, "shadow_samples": {"min": 16, "max": 16}},
  "materials": {"floor": {"type": "matte", "color": [0.8, 0.5, 0.2]}},
  "objects": [{"type": "quad", "corner": [-10, 0, -10], "edge_u": [0, 0, 20], "edge_v": [20, 0, 0], "material": "floor"}],
)";

using Reference = std::function<Color(const Vec3d& pFloor)>;

// Mean of the reference over the pixel with an n×n midpoint rule.
Color pixelAverage(const PerspectiveCamera& camera, const Reference& reference, int x, int y, int n) {
    Color sum;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) sum += reference(floorPoint(camera, x + (i + 0.5) / n, y + (j + 0.5) / n));
    return sum / float(n * n);
}

void expectMatchesReference(const std::string& lights, const Reference& reference,
                            const std::vector<std::string>& overrides = {}) {
    const std::string json = std::string(kFloorScene) + lights + "}";
    std::vector<std::vector<Color>> values(kSize * kSize);
    for (int k = 0; k < kSeeds; ++k) {
        std::vector<std::string> settings = overrides;
        settings.push_back("render.seed=" + std::to_string(k));
        const Rendered r = renderText(json, settings);
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) values[size_t(y * kSize + x)].push_back(r.film->rgb(x, y));
    }
    const Rendered r0 = renderText(json);
    const PerspectiveCamera camera(r0.scene.camera, kSize, kSize);
    double worstT = 0, sumRelative = 0;
    double sumDifference[3] = {}, sumVariance[3] = {}, sumSlack[3] = {};
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const Color ref = pixelAverage(camera, reference, x, y, 16);
            const Color coarse = pixelAverage(camera, reference, x, y, 8);
            const std::vector<Color>& v = values[size_t(y * kSize + x)];
            for (int c = 0; c < 3; ++c) {
                double mean = 0, var = 0;
                for (const Color& s : v) mean += s[c];
                mean /= kSeeds;
                for (const Color& s : v) var += (s[c] - mean) * (s[c] - mean);
                var /= kSeeds - 1;
                const double standardError = std::sqrt(var / kSeeds);
                // Quadrature error of the reference and float rounding of the renderer.
                const double slack = 2 * std::abs(double(ref[c]) - coarse[c]) + 1e-5 * ref[c];
                const double excess = std::max(0.0, std::abs(mean - ref[c]) - slack);
                const double t = excess > 0 ? excess / standardError : 0;
                worstT = std::max(worstT, t);
                EXPECT_LT(t, kMaxT) << "pixel " << x << "," << y << " channel " << c << ": mean " << mean
                                    << " reference " << ref[c] << " standard error " << standardError;
                sumRelative += (mean - ref[c]) / ref[c];
                sumDifference[c] += mean - ref[c];
                sumVariance[c] += standardError * standardError;
                sumSlack[c] += slack;
            }
        }
    // The image as a whole, per channel: the summed deviation against its standard error
    // (pixels' estimates are independent), which sees a bias far below one pixel's noise.
    for (int c = 0; c < 3; ++c) {
        const double excess = std::max(0.0, std::abs(sumDifference[c]) - sumSlack[c]);
        EXPECT_LT(excess, kMaxT * std::sqrt(sumVariance[c]))
            << "channel " << c << ": image sum off by " << sumDifference[c] << ", standard error "
            << std::sqrt(sumVariance[c]);
    }
    testing::Test::RecordProperty("worst_t", std::to_string(worstT));
    // And the average relative deviation over all pixels and channels is within 1%.
    EXPECT_LT(std::abs(sumRelative / (kSize * kSize * 3)), 0.01);
}

// HARD_CASES.md's rectangle: 2 × 3 at height 1.5 with a corner above the origin, radiance
// (1, 2, 3); the floors below are checked under each light-sampling strategy and estimator.
const char* kQuadLight =
    R"("lights": [{"type": "quad", "corner": [0, 1.5, 0], "edge_u": [2, 0, 0], "edge_v": [0, 0, 3], "radiance": [1, 2, 3]}])";
const std::vector<Vec3d> kQuadVertices = {{0, 1.5, 0}, {2, 1.5, 0}, {2, 1.5, 3}, {0, 1.5, 3}};

void expectQuadLightMatches(const std::vector<std::string>& overrides) {
    const Color radiance(1.0f, 2.0f, 3.0f), albedo(0.8f, 0.5f, 0.2f);
    expectMatchesReference(
        kQuadLight,
        [&](const Vec3d& p) {
            const double psa = polygonProjectedSolidAngle(p, {0, 1, 0}, kQuadVertices);
            return albedo * radiance * float(psa / M_PI);
        },
        overrides);
}

TEST(Analytic, QuadLightOverMatteFloorMatchesLambertPolygon) { expectQuadLightMatches({"render.light_sampling=\"area\""}); }

TEST(Analytic, QuadLightWithSolidAngleSampling) { expectQuadLightMatches({"render.light_sampling=\"solid_angle\""}); }

TEST(Analytic, QuadLightWithRatioEstimator) { expectQuadLightMatches({"render.estimator=\"ratio\""}); }

// The rectangle over a plastic floor: kd/π·L·PSA + ks·(e + 2)/(2π)·L·D(r), D Arvo's
// moment of order e about the mirror direction r of the direction to the camera.
void expectPlasticUnderQuadLightMatches(std::vector<std::string> overrides) {
    const Color radiance(1.0f, 2.0f, 3.0f), kd(0.5f, 0.3f, 0.1f), ks(0.4f, 0.4f, 0.4f);
    const int exponent = 20;
    overrides.push_back(R"(materials.floor={"type": "plastic", "color": [0.5, 0.3, 0.1], "specular": 0.4, "exponent": 20})");
    const Vec3d eye(0.3, 1, 0.4), n(0, 1, 0);
    expectMatchesReference(
        kQuadLight,
        [&](const Vec3d& p) {
            const Vec3d wo = normalize(eye - p);
            const Vec3d r = n * (2 * dot(wo, n)) - wo;
            const double psa = polygonProjectedSolidAngle(p, n, kQuadVertices);
            const double moment = polygonPhongMoment(p, n, r, exponent, kQuadVertices);
            return radiance * (kd * float(psa / M_PI) + ks * float((exponent + 2) / (2 * M_PI) * moment));
        },
        overrides);
}

TEST(Analytic, QuadLightOverPlasticFloorMatchesArvoMoment) {
    expectPlasticUnderQuadLightMatches({"render.light_sampling=\"area\""});
}

TEST(Analytic, PlasticWithSolidAngleSampling) { expectPlasticUnderQuadLightMatches({"render.light_sampling=\"solid_angle\""}); }

TEST(Analytic, PlasticWithRatioEstimator) { expectPlasticUnderQuadLightMatches({"render.estimator=\"ratio\""}); }

TEST(Analytic, PointLightOverMatteFloorIsCosineOverDistanceSquared) {
    const Color intensity(2.0f, 1.0f, 0.5f), albedo(0.8f, 0.5f, 0.2f);
    const Vec3d light(0.1, 1.7, 0.6);
    const std::string lights = R"("lights": [{"type": "point", "position": [0.1, 1.7, 0.6], "intensity": [2, 1, 0.5]}])";
    expectMatchesReference(lights, [&](const Vec3d& p) {
        const Vec3d d = light - p;
        const double r2 = dot(d, d), cosTheta = d.y / std::sqrt(r2);
        return albedo * intensity * float(cosTheta / r2 / M_PI);
    });
}

TEST(Analytic, ImageCentreUnderCornerOfLightIsTheTabulatedFactor) {
    // One pixel's worth of the same check without the statistics: with the camera centred on
    // the light's corner, the mean of the four central pixels converges to ρ/π·πL·F.
    const std::string json = std::string(R"({
      "film": {"width": 2, "height": 2},
      "camera": {"position": [0, 1, 0], "look_at": [0, 0, 0], "up": [0, 0, 1], "vfov": 0.01},
      "render": {"spp": 64, "shadow_samples": {"min": 256, "max": 256}},
      "materials": {"floor": {"type": "matte", "color": 1}},
      "objects": [{"type": "quad", "corner": [-10, 0, -10], "edge_u": [0, 0, 20], "edge_v": [20, 0, 0], "material": "floor"}],
      "lights": [{"type": "quad", "corner": [0, 1.5, 0], "edge_u": [2, 0, 0], "edge_v": [0, 0, 3], "radiance": 1}]})");
    const Rendered r = renderText(json);
    double mean = 0;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) mean += r.film->rgb(x, y).g / 4.0;
    // L·F = 0.1880837 (ρ = 1, L = 1). 4·64·256 stratified samples of a smooth integrand:
    // the error is far below 0.5%.
    EXPECT_NEAR(mean, 0.1880837, 0.005 * 0.1880837);
}

}  // namespace
}  // namespace penumbra
