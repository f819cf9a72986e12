// Bump mapping: the perturbed normal of a linear height field is exactly the analytic one, by
// central differences and by the pattern's gradient; for every pattern with a gradient the normal
// is the one an accurate numerical derivative of the height gives; amount 0 changes nothing, bit
// for bit; and for any amount, texture and viewing angle the shading normal is finite, unit
// length and faces the viewer (no black speckles, no NaN).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "math/hash.h"
#include "textures/bump.h"
#include "textures/marble_pattern.h"
#include "textures/noise_pattern.h"
#include "textures/wood_pattern.h"
#include "textures/texture.h"

namespace penumbra {
namespace {

// h(p) = g·p: a tilted plane of height, whose bumped normal is known in closed form; with or
// without its gradient, so both of BumpMap's ways are tested.
class LinearPattern final : public Pattern {
  public:
    LinearPattern(const Vec3& g, bool withGradient) : g_(g), withGradient_(withGradient) {}
    float value(const Vec3& p) const override { return dot(g_, p); }
    bool hasGradient() const override { return withGradient_; }
    Vec3 gradient(const Vec3&) const override { return g_; }

  private:
    Vec3 g_;
    bool withGradient_;
};

std::shared_ptr<const Texture> texture(std::unique_ptr<Pattern> pattern, const Transform& textureFromObject = {}) {
    return std::make_shared<Texture>(std::move(pattern), textureFromObject, ColorRamp({Color(0.0f), Color(1.0f)}));
}

SurfaceHit flatHit() {
    SurfaceHit hit;
    hit.p = hit.pObject = {0.3f, 0.0f, -0.2f};
    hit.ng = hit.ns = {0, 1, 0};
    hit.wo = normalize(Vec3(0.2f, 1, 0.1f));
    hit.dpdu = {1, 0, 0};
    hit.dpdv = {0, 0, 1};
    return hit;
}

TEST(Bump, LinearHeightGivesTheAnalyticNormal) {
    // Displacing the plane y = 0 by a·(gx·x + gz·z) gives the normal ∝ (−a·gx, 1, −a·gz): within
    // the rounding of central differences without the gradient, to float rounding with it.
    const Vec3 g(0.5f, 7.0f, -0.25f);  // the y part is along the normal and must not matter
    const float a = 0.8f;
    for (bool withGradient : {false, true}) {
        BumpMap bump(texture(std::make_unique<LinearPattern>(g, withGradient)), a);
        SurfaceHit hit = flatHit();
        bump.apply(hit);
        const Vec3 expected = normalize(Vec3(-a * g.x, 1, -a * g.z));
        const double tolerance = withGradient ? 1e-6 : 1e-3;
        EXPECT_NEAR(hit.ns.x, expected.x, tolerance) << withGradient;
        EXPECT_NEAR(hit.ns.y, expected.y, tolerance) << withGradient;
        EXPECT_NEAR(hit.ns.z, expected.z, tolerance) << withGradient;
        EXPECT_EQ(hit.ng, Vec3(0, 1, 0));  // the geometric normal is never touched
    }
}

TEST(Bump, ObjectSpaceDerivativesFollowTheObjectAndTextureTransforms) {
    // An object scaled by 2 (objectFromWorld = ½): the same world displacement field needs
    // twice the object-space slope; a texture scaled by 3 along x (textureFromObject) triples it.
    const float a = 0.5f;
    for (bool withGradient : {false, true}) {
        for (float textureScale : {1.0f, 3.0f}) {
            BumpMap bump(texture(std::make_unique<LinearPattern>(Vec3(1, 0, 0), withGradient),
                                 Transform::scale({textureScale, 1, 1})),
                         a);
            SurfaceHit hit = flatHit();
            for (Vec3& row : hit.objectFromWorld.rows) row = row * 0.5f;
            bump.apply(hit);
            const Vec3 expected = normalize(Vec3(-a * 0.5f * textureScale, 1, 0));
            EXPECT_NEAR(hit.ns.x, expected.x, 1e-3) << withGradient << " " << textureScale;
            EXPECT_NEAR(hit.ns.y, expected.y, 1e-3) << withGradient << " " << textureScale;
        }
    }
}

// For each pattern with an analytic gradient, the bumped normal is the one the exact surface
// gradient gives. The reference differentiates the height along the surface numerically, in
// double, by central differences with steps of 1/20, 1/40 and 1/80 of the pattern's finest
// feature, extrapolated twice (Richardson), through an oblique, scaled object and texture
// placement; the float rounding of its sample points limits it to ~1e-4 of |∇h|. The gradient the bumped normal n′
// stands for, (n − n′/(n′·n))/amount (n′ ∝ n − amount·∇ₛh), must agree within 2e-4 of |∇ₛh| in
// median and within 2e-3 at 99 % of the points.
// Points where the two extrapolations disagree by more than 1 % (kinks and jumps: turbulence
// where the noise is zero, the marble's crests, the wood's ring boundaries) are left out, and
// must be few.
TEST(Bump, AnalyticNormalForEveryPattern) {
    struct Case {
        const char* name;
        std::unique_ptr<Pattern> pattern;
        float finest;  // the size of the pattern's finest feature, texture units
    };
    std::vector<Case> cases;
    NoisePatternParams noise;
    noise.fbm.octaves = 4;  // the finest octave has 8 cells per unit
    cases.push_back({"fbm", std::make_unique<NoisePattern>(noise), 1.0f / 8});
    noise.turbulence = true;
    cases.push_back({"turbulence", std::make_unique<NoisePattern>(noise), 1.0f / 8});
    noise.turbulence = false;
    noise.interpolation = Interpolation::Cosine;
    cases.push_back({"value-noise fbm", std::make_unique<NoisePattern>(noise), 1.0f / 8});
    MarbleParams marble;
    marble.turbulence = 0.6f;  // bands bent by 0.6·2π·∇fbm: features down to ~1/50
    cases.push_back({"marble", std::make_unique<MarblePattern>(marble), 1.0f / 50});
    WoodParams wood;
    cases.push_back({"wood", std::make_unique<WoodPattern>(wood), 1.0f / 8});
    const Transform textureFromObject =
        Transform::translate({0.3f, -0.2f, 0.25f}) * Transform::rotate(35, {1, 2, -1}) * Transform::scale({2.5f, 1.5f, 3});
    // objectFromWorld: a rotation scaled by 0.8 (an object scaled by 1.25).
    const Transform objectFromWorld = Transform::scale({0.8f, 0.8f, 0.8f}) * Transform::rotate(50, {0.2f, 1, 0.4f});
    const float amount = 0.04f;
    for (Case& c : cases) {
        ASSERT_TRUE(c.pattern->hasGradient()) << c.name;
        const auto height = texture(std::move(c.pattern), textureFromObject);
        const BumpMap bump(height, amount);
        SampleStream rng(hashWords(11, uint64_t(c.name[0]), uint64_t(c.name[1])));
        int compared = 0, skipped = 0;
        double worst = 0;
        std::vector<double> errors;
        for (int i = 0; i < 2000; ++i) {
            SurfaceHit hit;
            hit.ng = hit.ns = normalize(Vec3(rng.next() * 2 - 1, rng.next() * 2 - 1, rng.next() * 2 - 1));
            hit.wo = hit.ng;
            hit.dpdu = Vec3(rng.next(), rng.next(), rng.next());
            // Small coordinates keep the reference's sample points fine (texture space within ~0.5
            // of its origin, where a float step is 3e-8).
            hit.p = Vec3(rng.next() - 0.5f, rng.next() - 0.5f, rng.next() - 0.5f) * 0.2f;
            const Mat4& m = objectFromWorld.matrix();
            for (int r = 0; r < 3; ++r) hit.objectFromWorld.rows[r] = {m.m[r][0], m.m[r][1], m.m[r][2]};
            hit.pObject = objectFromWorld.point(hit.p);
            // The reference: the surface gradient of h along an orthonormal frame of the surface;
            // the finest feature in world units is c.finest over the texture's largest scale (3)
            // and the object's 0.8.
            const Frame frame = Frame::fromNormal(hit.ns);
            const double step = 0.05 * c.finest / (3 * 0.8);
            Vec3d reference, coarser, forward, backward;
            for (const Vec3& direction : {frame.s, frame.t}) {
                const Vec3 d = hit.objectFromWorld.apply(direction);
                auto h = [&](double t) { return double(height->value(hit.pObject + d * float(t))); };
                auto central = [&](double t) { return (h(t) - h(-t)) / (2 * t); };
                const double d1 = central(step), d2 = central(step / 2), d4 = central(step / 4);
                const double r1 = (4 * d2 - d1) / 3, r2 = (4 * d4 - d2) / 3;
                reference = reference + Vec3d(direction) * ((16 * r2 - r1) / 15);
                coarser = coarser + Vec3d(direction) * r1;
                forward = forward + Vec3d(direction) * ((h(step / 4) - h(0)) / (step / 4));
                backward = backward + Vec3d(direction) * ((h(0) - h(-step / 4)) / (step / 4));
            }
            // A kink or jump inside the stencils: its two extrapolations, or the one-sided slopes
            // either side of the point, disagree.
            const double scale = std::max({length(reference), length(forward), length(backward), 1.0});
            const bool smooth = length(coarser - reference) <= 1e-2 * scale && length(forward - backward) <= 0.2 * scale;
            if (!smooth) {
                ++skipped;
                continue;
            }
            const Vec3d n(hit.ns);
            bump.apply(hit);
            const Vec3d bumped(hit.ns);
            const Vec3d implied = (n - bumped / dot(bumped, n)) / double(amount);
            const double error = length(implied - reference) / std::max(length(reference), 1.0);
            worst = std::max(worst, error);
            errors.push_back(error);
            ++compared;
        }
        std::sort(errors.begin(), errors.end());
        const double median = errors[errors.size() / 2], p99 = errors[errors.size() * 99 / 100];
        // The median is the reference's own rounding; the last percent holds kinks its test let by.
        EXPECT_LT(median, 2e-4) << c.name << ": the bumped normal's gradient is, in median, " << median << " of |∇h| off";
        EXPECT_LT(p99, 2e-3) << c.name << ": the bumped normal's gradient is, at 1 % of points, " << p99 << " of |∇h| off";
        EXPECT_LT(skipped, 2000 / 4) << c.name << ": " << skipped << " points at kinks";
        EXPECT_GT(compared, 1500) << c.name;
        std::printf("%-16s median %.1e, 99 %% %.1e, worst %.1e of |grad h|; %d points, %d at kinks\n", c.name, median, p99,
                    worst, compared, skipped);
    }
}

TEST(Bump, AmountZeroChangesNothing) {
    NoisePatternParams params;
    BumpMap bump(texture(std::make_unique<NoisePattern>(params)), 0.0f);
    const SurfaceHit before = flatHit();
    SurfaceHit after = before;
    bump.apply(after);
    EXPECT_EQ(std::memcmp(&before.ns, &after.ns, sizeof(Vec3)), 0);
}

TEST(Bump, NormalsStayFiniteUnitAndVisible) {
    NoisePatternParams params;
    params.fbm.octaves = 6;
    SampleStream rng(hashWords(3, 4));
    int tilted = 0;
    for (float amount : {0.01f, 0.3f, 5.0f, 500.0f}) {
        BumpMap bump(texture(std::make_unique<NoisePattern>(params)), amount);
        for (int i = 0; i < 20000; ++i) {
            SurfaceHit hit;
            hit.ng = normalize(Vec3(rng.next() * 2 - 1, rng.next() * 2 - 1, rng.next() * 2 - 1));
            hit.ns = hit.ng;
            // Viewing directions down to grazing, always on the front side.
            Vec3 wo = normalize(Vec3(rng.next() * 2 - 1, rng.next() * 2 - 1, rng.next() * 2 - 1));
            if (dot(wo, hit.ng) < 0) wo = -wo;
            hit.wo = wo;
            hit.p = hit.pObject = Vec3(rng.next(), rng.next(), rng.next()) * 10.0f;
            // Tangents: sometimes degenerate (parallel to the normal, or zero).
            hit.dpdu = i % 7 == 0 ? Vec3() : (i % 11 == 0 ? hit.ng : Vec3(rng.next(), rng.next(), rng.next()));
            bump.apply(hit);
            ASSERT_TRUE(isFinite(hit.ns)) << i;
            ASSERT_NEAR(length(hit.ns), 1.0f, 1e-5) << i;
            ASSERT_GT(dot(hit.ns, hit.wo), 0.0f) << i;
            tilted += dot(hit.ns, hit.ng) < 0.999f;
        }
    }
    EXPECT_GT(tilted, 10000);  // the bump did move most normals
}

}  // namespace
}  // namespace penumbra
