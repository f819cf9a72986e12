// Bump mapping: the perturbed normal of a linear height field is exactly the analytic one;
// amount 0 changes nothing, bit for bit; and for any amount, texture and viewing angle the
// shading normal is finite, unit length and faces the viewer (no black speckles, no NaN).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "math/hash.h"
#include "textures/bump.h"
#include "textures/noise_pattern.h"
#include "textures/texture.h"

namespace penumbra {
namespace {

// h(p) = g·p: a tilted plane of height, whose bumped normal is known in closed form.
class LinearPattern final : public Pattern {
  public:
    explicit LinearPattern(const Vec3& g) : g_(g) {}
    float value(const Vec3& p) const override { return dot(g_, p); }

  private:
    Vec3 g_;
};

std::shared_ptr<const Texture> texture(std::unique_ptr<Pattern> pattern) {
    return std::make_shared<Texture>(std::move(pattern), Transform(), ColorRamp({Color(0.0f), Color(1.0f)}));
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
    // Displacing the plane y = 0 by a·(gx·x + gz·z) gives the normal ∝ (−a·gx, 1, −a·gz).
    const Vec3 g(0.5f, 7.0f, -0.25f);  // the y part is along the normal and must not matter
    const float a = 0.8f;
    BumpMap bump(texture(std::make_unique<LinearPattern>(g)), a);
    SurfaceHit hit = flatHit();
    bump.apply(hit);
    const Vec3 expected = normalize(Vec3(-a * g.x, 1, -a * g.z));
    EXPECT_NEAR(hit.ns.x, expected.x, 1e-3);
    EXPECT_NEAR(hit.ns.y, expected.y, 1e-3);
    EXPECT_NEAR(hit.ns.z, expected.z, 1e-3);
    EXPECT_EQ(hit.ng, Vec3(0, 1, 0));  // the geometric normal is never touched
}

TEST(Bump, ObjectSpaceDerivativesFollowTheObjectTransform) {
    // An object scaled by 2 (objectFromWorld = ½): the same world displacement field needs
    // twice the object-space slope.
    const float a = 0.5f;
    BumpMap bump(texture(std::make_unique<LinearPattern>(Vec3(1, 0, 0))), a);
    SurfaceHit hit = flatHit();
    for (Vec3& row : hit.objectFromWorld.rows) row = row * 0.5f;
    bump.apply(hit);
    const Vec3 expected = normalize(Vec3(-a * 0.5f, 1, 0));
    EXPECT_NEAR(hit.ns.x, expected.x, 1e-3);
    EXPECT_NEAR(hit.ns.y, expected.y, 1e-3);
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
