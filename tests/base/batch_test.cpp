// The batched (structure-of-arrays) paths that direct lighting runs as vector instructions,
// against the scalar arithmetic they replace, bit for bit, lane by lane, over random inputs and
// every batch size: images must not change when a loop vectorises (math/batch.h says why they
// can be equal). The Sobol' batch has its test in sampling_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "lights/quad_light.h"
#include "lights/spherical_rectangle.h"
#include "materials/lambert_lobe.h"
#include "materials/phong_lobe.h"
#include "math/hash.h"

namespace penumbra {
namespace {

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool sameBits(const Vec3& a, const Vec3& b) { return sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.z, b.z); }
bool sameBits(const Color& a, const Color& b) { return sameBits(a.r, b.r) && sameBits(a.g, b.g) && sameBits(a.b, b.b); }

Vec3 randomVec(SampleStream& rng, float scale) {
    return {(rng.next() * 2 - 1) * scale, (rng.next() * 2 - 1) * scale, (rng.next() * 2 - 1) * scale};
}

Vec3 randomDirection(SampleStream& rng) {
    for (;;) {
        const Vec3 w = randomVec(rng, 1);
        if (lengthSquared(w) > 1e-2f && lengthSquared(w) <= 1) return normalize(w);
    }
}

// A quad light's sample toward pLight as the scalar code computed it, one sample at a time.
LightSample scalarSample(const Vec3& pRef, const Vec3& pLight, const Vec3& n, float area, const Color& radiance,
                         float solidAnglePerSample) {
    const Vec3 d = pLight - pRef;
    const float inverseDistance = 1 / std::sqrt(lengthSquared(d));
    const Vec3 wi = d * inverseDistance;
    const float cosLight = -dot(wi, n);
    if (!(cosLight > 0)) return {pLight, wi, Color(), Color()};
    const float inversePdf =
        solidAnglePerSample > 0 ? solidAnglePerSample : area * cosLight * (inverseDistance * inverseDistance);
    return {pLight, wi, radiance, radiance * inversePdf};
}

// Rectangles (solid-angle sampling applies) and skewed parallelograms (area sampling), seen
// from points in front of and behind them; lanes of every batch size from 1 to 32.
TEST(Batches, QuadLightLanesEqualScalarSamples) {
    SampleStream rng(hashWords(13, 1));
    int solidAngleBatches = 0, backSamples = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        const bool rectangle = trial % 2 == 0;
        const Vec3 edgeU = randomVec(rng, 3);
        Vec3 edgeV = randomVec(rng, 3);
        if (rectangle) edgeV = cross(normalize(edgeU), randomDirection(rng)) * (0.5f + rng.next() * 2);
        if (lengthSquared(cross(edgeU, edgeV)) < 1e-3f) continue;
        const Parallelogram shape{randomVec(rng, 5), edgeU, edgeV};
        const Color radiance(1 + rng.next() * 9, rng.next() * 5, 0.5f);
        const LightSampling sampling = trial % 4 == 0 ? LightSampling::SolidAngle : LightSampling::Area;
        const QuadLight light(shape, radiance, sampling);
        const Vec3 pRef = randomVec(rng, 8);
        const int count = 1 + trial % kSampleBatch;
        float u[kSampleBatch], v[kSampleBatch];
        for (int i = 0; i < count; ++i) u[i] = rng.next(), v[i] = rng.next();
        LightSamples batch;
        light.sample(pRef, count, u, v, batch);

        SphericalRectangle spherical;
        const bool bySolidAngle =
            sampling == LightSampling::SolidAngle && rectangle &&
            spherical.init(Vec3d(pRef), Vec3d(shape.corner), Vec3d(shape.edgeU), Vec3d(shape.edgeV));
        solidAngleBatches += bySolidAngle;
        for (int i = 0; i < count; ++i) {
            const Vec3 pLight = bySolidAngle ? Vec3(spherical.sample(u[i], v[i])) : shape.point(u[i], v[i]);
            const LightSample expected = scalarSample(pRef, pLight, shape.normal(), shape.area(), radiance,
                                                      bySolidAngle ? float(spherical.solidAngle()) : 0.0f);
            const LightSample lane = batch[i];
            backSamples += expected.weight.isBlack();
            ASSERT_TRUE(sameBits(lane.pLight, expected.pLight) && sameBits(lane.wi, expected.wi) &&
                        sameBits(lane.Le, expected.Le) && sameBits(lane.weight, expected.weight))
                << "trial " << trial << " lane " << i << " of " << count;
        }
    }
    EXPECT_GT(solidAngleBatches, 300);  // both constructions were tested
    EXPECT_GT(backSamples, 1000);       // and both sides of the lights
}

// Each lobe's batched weightedF against f(wo, wi)·(weight·|n·wi|) one direction at a time, with
// directions on both sides of the surface and a normal n of its own (direct lighting passes the
// shading normal).
TEST(Batches, LobeLanesEqualScalarValues) {
    SampleStream rng(hashWords(13, 2));
    for (int trial = 0; trial < 2000; ++trial) {
        const Vec3 ns = randomDirection(rng), wo = faceForward(randomDirection(rng), ns);
        const Vec3 n = trial % 2 == 0 ? ns : randomDirection(rng);
        const Color albedo(rng.next(), rng.next(), rng.next());
        const LambertLobe lambert(albedo, ns);
        const PhongLobe phong(albedo, trial % 3 == 0 ? 1 + rng.next() * 50 : float(1 + trial % 64), ns, wo);
        const int count = 1 + trial % kSampleBatch;
        Vec3Batch wi;
        ColorBatch weight, values;
        for (int i = 0; i < count; ++i) {
            wi.set(i, randomDirection(rng));
            weight.set(i, Color(rng.next() * 10, rng.next(), rng.next() * 100));
        }
        for (const Lobe* lobe : {static_cast<const Lobe*>(&lambert), static_cast<const Lobe*>(&phong)}) {
            lobe->weightedF(wo, n, count, wi, weight, values);
            for (int i = 0; i < count; ++i)
                ASSERT_TRUE(sameBits(values[i], lobe->f(wo, wi[i]) * (weight[i] * std::abs(dot(n, wi[i])))))
                    << "trial " << trial << " lane " << i << " of " << count;
        }
    }
}

}  // namespace
}  // namespace penumbra
