// offsetRayOrigins (the two origins of one shading point, shared by all its shadow rays) against
// offsetRayOrigin (one ray's): the same bits for every direction on either side of n, also for
// normals with zero or negative-zero components (axis-aligned quads) and points at ±0; and each
// origin lies off p on its side along every axis n has a component on, and is p's on the others.
#include <gtest/gtest.h>

#include <cmath>

#include "math/float_error.h"
#include "math/hash.h"

namespace penumbra {
namespace {

bool sameBits(const Vec3& a, const Vec3& b) {
    return floatToBits(a.x) == floatToBits(b.x) && floatToBits(a.y) == floatToBits(b.y) &&
           floatToBits(a.z) == floatToBits(b.z);
}

// A coordinate of any sign and a wide range of magnitudes, sometimes exactly ±0.
float coordinate(SampleStream& rng) {
    const float u = rng.next();
    if (u < 0.05f) return u < 0.025f ? 0.0f : -0.0f;
    return (rng.next() < 0.5f ? -1.0f : 1.0f) * std::ldexp(rng.next(), int(rng.next() * 40) - 20);
}

// A normal, a third of them along an axis (the others' components ±0).
Vec3 normal(SampleStream& rng) {
    if (rng.next() < 0.33f) {
        Vec3 n(rng.next() < 0.5f ? 0.0f : -0.0f, rng.next() < 0.5f ? 0.0f : -0.0f, rng.next() < 0.5f ? 0.0f : -0.0f);
        n[size_t(rng.next() * 2.999f)] = rng.next() < 0.5f ? -1.0f : 1.0f;
        return n;
    }
    return normalize(Vec3(rng.next() * 2 - 1, rng.next() * 2 - 1, rng.next() * 2 - 1));
}

TEST(OffsetRayOrigins, GiveOffsetRayOriginsBitsOnEitherSide) {
    SampleStream rng(hashWords(13, 7));
    int compared = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const Vec3 p(coordinate(rng), coordinate(rng), coordinate(rng));
        const Vec3 pError = abs(p) * gamma(4) + Vec3(rng.next(), rng.next(), rng.next()) * 1e-6f;
        const Vec3 n = normal(rng);
        const OffsetOrigins origins = offsetRayOrigins(p, pError, n);
        for (const float side : {1.0f, -1.0f}) {
            // A direction on that side, and n itself (w·n exactly ±|n|²).
            const Vec3 w = rng.next() < 0.2f ? n * side
                                             : faceForward(normalize(Vec3(rng.next() * 2 - 1, rng.next() * 2 - 1,
                                                                          rng.next() * 2 - 1)),
                                                           n * side);
            if (dot(w, n) == 0) continue;
            const Vec3 expected = offsetRayOrigin(p, pError, n, w);
            EXPECT_TRUE(sameBits(origins.toward(w, n), expected))
                << "p " << p.x << " " << p.y << " " << p.z << " n " << n.x << " " << n.y << " " << n.z;
            ++compared;
        }
    }
    EXPECT_GT(compared, 39000);
}

TEST(OffsetRayOrigins, LieOffThePointOnTheirSide) {
    SampleStream rng(hashWords(13, 8));
    for (int trial = 0; trial < 20000; ++trial) {
        const Vec3 p(coordinate(rng), coordinate(rng), coordinate(rng));
        const Vec3 pError = abs(p) * gamma(4) + Vec3(1e-7f, 1e-7f, 1e-7f);
        const Vec3 n = normal(rng);
        const OffsetOrigins origins = offsetRayOrigins(p, pError, n);
        for (int i = 0; i < 3; ++i) {
            if (n[i] > 0) {
                EXPECT_GT(origins.above[i], p[i]);
                EXPECT_LT(origins.below[i], p[i]);
            } else if (n[i] < 0) {
                EXPECT_LT(origins.above[i], p[i]);
                EXPECT_GT(origins.below[i], p[i]);
            } else {  // no offset along this axis: the coordinate is p's (p + ±0, so −0 may become +0)
                EXPECT_EQ(origins.above[i], p[i]);
                EXPECT_EQ(origins.below[i], p[i]);
            }
        }
    }
}

}  // namespace
}  // namespace penumbra
