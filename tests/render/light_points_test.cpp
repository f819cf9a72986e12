// LightPoints, the memo of a quad light's two sample streams: whatever it holds and however its
// chunks fall, every point it copies must be the stream's point of that number, bit for bit
// (the images are pinned by hashes against the code that made each point on its own).

#include <gtest/gtest.h>

#include <cstring>

#include "integrator/direct_lighting.h"
#include "math/hash.h"
#include "math/sobol2d.h"

namespace penumbra {
namespace {

// Room for a copy of both streams' chunks and the last block's overrun (what the renderer's
// ShadowScratch arrays give).
constexpr int kRoom = 2 * LightPoints::kChunk + LightPoints::kCopyBlock;

void expectPoints(const ScrambledSobol2D& sequence, uint32_t number, int n, const float* u, const float* v,
                  uint64_t trial) {
    for (int i = 0; i < n; ++i) {
        float ui, vi;
        sequence.point(number + uint32_t(i), ui, vi);
        ASSERT_EQ(std::memcmp(&u[i], &ui, sizeof ui), 0) << "trial " << trial << " lane " << i;
        ASSERT_EQ(std::memcmp(&v[i], &vi, sizeof vi), 0) << "trial " << trial << " lane " << i;
    }
}

// A pixel's samples in order, as the renderer asks: both streams' block of each sample, stream by
// stream or both at once, some samples in two pieces (a batch that fills up), the pixel's numbers
// ending anywhere, some past 2³².
TEST(LightPoints, CopiesEachStreamsPointsThroughItsChunks) {
    for (uint64_t trial = 0; trial < 400; ++trial) {
        LightPoints points;
        points.a = ScrambledSobol2D(mix64(trial));
        points.b = ScrambledSobol2D(mix64(trial) + 1);
        const int perStream = 1 + int(trial % 16), samples = 1 + int(mix64(trial) % 24);
        const uint32_t base = trial % 2 ? 0u : 0xffffffffu - uint32_t(trial % 200);
        const uint32_t indexEnd = base + uint32_t(samples * perStream);
        for (int s = 0; s < samples; ++s) {
            const uint32_t number = base + uint32_t(s * perStream);
            if (trial % 4 == 1) {  // both streams in one call, as a batch of both takes them
                float u[kRoom], v[kRoom];
                points.copyBoth(number, perStream, indexEnd, u, v);
                expectPoints(points.a, number, perStream, u, v, trial);
                expectPoints(points.b, number, perStream, u + perStream, v + perStream, trial);
                continue;
            }
            const int split = trial % 3 == 0 ? perStream / 2 : 0;  // pieces [0, split), [split, perStream)
            for (int stream = 0; stream < 2; ++stream)
                for (int piece = split > 0 ? 0 : 1; piece < 2; ++piece) {
                    const int begin = piece == 0 ? 0 : split, n = piece == 0 ? split : perStream - split;
                    float u[kRoom], v[kRoom];
                    points.copy(stream, number + uint32_t(begin), n, indexEnd, u, v);
                    expectPoints(stream == 0 ? points.a : points.b, number + uint32_t(begin), n, u, v, trial);
                }
        }
    }
}

// Requests in no order at all (a slot that keys share in turn, adaptive extensions, an
// indexEnd that is wrong): still the right points, only more work.
TEST(LightPoints, CopiesTheRightPointsInAnyOrder) {
    LightPoints points;
    points.a = ScrambledSobol2D(17);
    points.b = ScrambledSobol2D(18);
    for (uint64_t trial = 0; trial < 5000; ++trial) {
        const uint32_t number = uint32_t(mix64(trial) % 200) - 100u;
        const int n = 1 + int(mix64(trial + 1) % LightPoints::kChunk);
        const uint32_t indexEnd = uint32_t(mix64(trial + 2) % 300) - 100u;
        const int stream = int(trial % 2);
        if (trial % 97 == 0) points.count = 0;  // as a rederived slot
        float u[kRoom], v[kRoom];
        points.copy(stream, number, n, indexEnd, u, v);
        expectPoints(stream == 0 ? points.a : points.b, number, n, u, v, trial);
    }
}

}  // namespace
}  // namespace penumbra
