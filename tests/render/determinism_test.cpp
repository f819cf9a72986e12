// Bit-identical output: every random number is keyed by (pixel, sample, dimension, seed), so
// thread count, tile size and crop window must not change a single bit of any channel.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "core/parallel.h"
#include "support/render_text.h"

namespace penumbra {
namespace {

const std::string kScene = PENUMBRA_SOURCE_DIR "/scenes/default.json";

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The default scene, small and fast, with every AOV on.
const std::vector<std::string> kSmall = {"film.width=96", "film.height=72", "render.spp=4",
                                         "output.aovs=[\"depth\",\"normal\",\"albedo\",\"samples\"]"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
    base.insert(base.end(), more.begin(), more.end());
    return base;
}

void expectSamePixels(const Film& a, const Film& b, const PixelBounds& window) {
    int differing = 0;
    for (int y = window.y0; y < window.y1; ++y)
        for (int x = window.x0; x < window.x1; ++x) {
            const Color ca = a.rgb(x, y), cb = b.rgb(x, y);
            if (std::memcmp(&ca, &cb, sizeof ca) != 0 || a.alpha(x, y) != b.alpha(x, y)) ++differing;
        }
    EXPECT_EQ(differing, 0);
}

template <typename T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(Determinism, ThreadLimitIsInForce) {
    {
        const ThreadLimit one(1);
        EXPECT_EQ(activeThreadLimit(), 1);
        {
            const ThreadLimit two(2);
            EXPECT_EQ(activeThreadLimit(), 1);  // TBB keeps the most restrictive limit alive
        }
    }
    EXPECT_EQ(activeThreadLimit(), hardwareThreads());
}

TEST(Determinism, OneAndTwoThreadsAreBitIdentical) {
    const std::string text = readFile(kScene);
    const Rendered one = renderText(text, kSmall, 1);
    const Rendered two = renderText(text, kSmall, 2);
    EXPECT_TRUE(sameBytes(one.film->rgbBuffer(), two.film->rgbBuffer()));
    EXPECT_TRUE(sameBytes(one.film->alphaBuffer(), two.film->alphaBuffer()));
    EXPECT_TRUE(sameBytes(one.film->depthBuffer(), two.film->depthBuffer()));
    EXPECT_TRUE(sameBytes(one.film->normalBuffer(), two.film->normalBuffer()));
    EXPECT_TRUE(sameBytes(one.film->albedoBuffer(), two.film->albedoBuffer()));
    EXPECT_TRUE(sameBytes(one.film->samplesBuffer(), two.film->samplesBuffer()));
    EXPECT_EQ(one.stats.rays.total(), two.stats.rays.total());
}

TEST(Determinism, TileSizeDoesNotMatter) {
    const std::string text = readFile(kScene);
    const Rendered a = renderText(text, with(kSmall, {"render.tile_size=7"}), 2);
    const Rendered b = renderText(text, with(kSmall, {"render.tile_size=32"}), 2);
    EXPECT_TRUE(sameBytes(a.film->rgbBuffer(), b.film->rgbBuffer()));
    EXPECT_TRUE(sameBytes(a.film->samplesBuffer(), b.film->samplesBuffer()));
}

TEST(Determinism, CropEqualsTheSamePixelsOfTheFullFrame) {
    const std::string text = readFile(kScene);
    const Rendered full = renderText(text, kSmall, 2);
    const PixelBounds window{13, 61, 9, 40};
    const Rendered crop = renderText(text, with(kSmall, {"film.pixel_bounds=[13,61,9,40]"}), 2);
    ASSERT_EQ(crop.film->dataWindow(), window);
    EXPECT_EQ(crop.film->fullWidth(), 96);
    expectSamePixels(*full.film, *crop.film, window);
}

TEST(Determinism, SeedChangesTheNoiseOnly) {
    const std::string text = readFile(kScene);
    const Rendered a = renderText(text, kSmall, 2);
    const Rendered b = renderText(text, with(kSmall, {"render.seed=1"}), 2);
    EXPECT_FALSE(sameBytes(a.film->rgbBuffer(), b.film->rgbBuffer()));
    // Same image up to noise: the mean over the frame agrees to 1%.
    double ma = 0, mb = 0;
    for (const Color& c : a.film->rgbBuffer()) ma += c.g;
    for (const Color& c : b.film->rgbBuffer()) mb += c.g;
    EXPECT_NEAR(ma / mb, 1.0, 0.01);
}

}  // namespace
}  // namespace penumbra

namespace penumbra {
namespace {

TEST(Determinism, CompactAndExpandedShapesAreBitIdentical) {
    // render.shape_storage keeps analytic shapes as the scene gave them or expanded; expand() is
    // make()'s own computation, so every hit, and every pixel, is the same.
    for (const char* scene : {"/scenes/cones.json", "/scenes/seed.json"}) {
        const std::string text = readFile(std::string(PENUMBRA_SOURCE_DIR) + scene);
        const std::vector<std::string> small = {"film.width=64", "film.height=48", "render.spp=4",
                                                "output.aovs=[\"depth\",\"normal\",\"albedo\"]"};
        const Rendered compact = renderText(text, with(small, {"render.shape_storage=\"compact\""}));
        const Rendered expanded = renderText(text, with(small, {"render.shape_storage=\"expanded\""}));
        expectSamePixels(*compact.film, *expanded.film, compact.film->dataWindow());
        EXPECT_TRUE(sameBytes(compact.film->depthBuffer(), expanded.film->depthBuffer())) << scene;
        EXPECT_TRUE(sameBytes(compact.film->normalBuffer(), expanded.film->normalBuffer())) << scene;
    }
}

}  // namespace
}  // namespace penumbra
