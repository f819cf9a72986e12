// The compositing layers (integrator/layers.h): the light-path AOVs and the light groups each
// sum to the beauty on every shipped scene; turning them on leaves the beauty bit-identical;
// the shadow matte is exactly 0 where lit and 1 in umbra, with a noise-free unshadowed light
// under the ratio estimator; light groups are named by the scene and checked.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "image/aov.h"
#include "image/exr_writer.h"
#include "math/polygon_moments.h"
#include "support/render_text.h"
#include "support/shadow_setup.h"

namespace penumbra {
namespace {

const char* kLightPaths = R"(["diffuse_direct", "specular_direct", "reflection", "transmission", "emission"])";

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> shippedScenes() {
    std::vector<std::string> scenes;
    for (const auto& e : std::filesystem::directory_iterator(PENUMBRA_SOURCE_DIR "/scenes"))
        if (e.path().extension() == ".json") scenes.push_back(e.path().string());
    std::sort(scenes.begin(), scenes.end());
    return scenes;
}

Color layerColor(const Film& film, Aov aov, int group, int x, int y) {
    const FilmChannels c = film.channels(aov, group);
    const PixelBounds& w = film.dataWindow();
    const float* p = c.first + (size_t(y - w.y0) * size_t(w.width()) + size_t(x - w.x0)) * c.stride;
    return {p[0], p[1], p[2]};
}

float layerValue(const Film& film, Aov aov, int group, int channel, int x, int y) {
    const FilmChannels c = film.channels(aov, group);
    const PixelBounds& w = film.dataWindow();
    return c.first[(size_t(y - w.y0) * size_t(w.width()) + size_t(x - w.x0)) * c.stride + size_t(channel)];
}

// Every layer term is non-negative, so the sums differ from the beauty only by the rounding of
// additions run in another order (and of weights multiplied on the way down, not up): a few
// hundred float operations per pixel at most, each within 2^-24 relative — 1e-5 of the total
// leaves a wide margin, and a term dropped or counted twice (≥ 1e-3 of a pixel for any light
// that matters) fails it.
void expectSumsToBeauty(const Film& film, const std::vector<Aov>& parts, bool perGroup, const std::string& what) {
    const PixelBounds& w = film.dataWindow();
    int bad = 0;
    double worst = 0;
    for (int y = w.y0; y < w.y1; ++y)
        for (int x = w.x0; x < w.x1; ++x) {
            Color sum;
            for (Aov aov : parts) {
                const int groups = perGroup ? int(film.lightGroups().size()) : 1;
                for (int g = 0; g < groups; ++g) sum += layerColor(film, aov, g, x, y);
            }
            const Color beauty = film.rgb(x, y);
            for (int k = 0; k < 3; ++k) {
                const double error = std::abs(double(sum[k]) - beauty[k]);
                const double bound = 1e-5 * std::max(double(beauty[k]), double(sum[k])) + 1e-30;
                worst = std::max(worst, error / std::max(1e-30, double(beauty[k])));
                if (error > bound && ++bad <= 5)
                    ADD_FAILURE() << what << " pixel " << x << "," << y << " channel " << k << ": sum " << sum[k]
                                  << " beauty " << beauty[k];
            }
        }
    EXPECT_EQ(bad, 0) << what << " (worst relative difference " << worst << ")";
}

const std::vector<std::string> kSmall = {"film.width=40", "film.height=30", "render.spp=2"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
    base.insert(base.end(), more.begin(), more.end());
    return base;
}

TEST(Layers, LightPathsAndLightGroupsSumToTheBeautyOnEveryShippedScene) {
    const std::vector<std::string> scenes = shippedScenes();
    ASSERT_GE(scenes.size(), 5u);
    for (const std::string& file : scenes) {
        SCOPED_TRACE(file);
        const std::string aovs = std::string(kLightPaths).insert(1, "\"light_groups\", \"shadow\", ");
        const Rendered r = renderText(readFile(file), with(kSmall, {"output.aovs=" + aovs}));
        ASSERT_GE(r.film->lightGroups().size(), 1u);
        expectSumsToBeauty(*r.film,
                           {Aov::DiffuseDirect, Aov::SpecularDirect, Aov::Reflection, Aov::Transmission, Aov::Emission},
                           false, "light paths");
        expectSumsToBeauty(*r.film, {Aov::LightGroups}, true, "light groups");
    }
}

TEST(Layers, BeautyIsBitIdenticalWithLayersOn) {
    for (const std::string name : {"seed", "default"}) {
        const std::string text = readFile(PENUMBRA_SOURCE_DIR "/scenes/" + name + ".json");
        const Rendered plain = renderText(text, kSmall);
        const Rendered layered = renderText(
            text, with(kSmall, {std::string("output.aovs=") + R"(["light_groups", "shadow", "reflection"])"}));
        EXPECT_EQ(std::memcmp(plain.film->rgbBuffer().data(), layered.film->rgbBuffer().data(),
                              plain.film->rgbBuffer().size() * sizeof(Color)),
                  0)
            << name;
        EXPECT_EQ(plain.stats.rays.total(), layered.stats.rays.total()) << name;
    }
}

// Two named groups and a default one; the glass sphere sends part of every light into reflection
// and transmission, the mirror into reflection, the plastic into specular.
const char* kGroupScene = R"({
  "film": {"width": 48, "height": 36},
  "camera": {"position": [0, 2, -6], "look_at": [0, 0.8, 0], "vfov": 45},
  "render": {"spp": 2},
  "materials": {"glass": {"type": "glass", "ior": 1.5, "absorption": [0.8, 0.9, 0.7], "density": 1},
                "mirror": {"type": "mirror", "color": 0.9},
                "shiny": {"type": "plastic", "color": [0.6, 0.3, 0.2], "specular": 0.4, "exponent": 40}},
  "lights": [
    {"type": "quad", "corner": [-1, 4, -1], "edge_u": [2, 0, 0], "edge_v": [0, 0, 2], "radiance": 8, "group": "key"},
    {"type": "quad", "corner": [1.8, 1, -3], "edge_u": [0, 0, 1], "edge_v": [0, 1, 0], "radiance": 5, "group": "key"},
    {"type": "point", "position": [-3, 3, -3], "intensity": 6, "group": "fill"},
    {"type": "point", "position": [0, 5, 3], "intensity": 4}],
  "objects": [
    {"type": "quad", "corner": [-5, 0, -5], "edge_u": [0, 0, 10], "edge_v": [10, 0, 0], "material": "shiny"},
    {"type": "quad", "corner": [-5, 0, 2], "edge_u": [10, 0, 0], "edge_v": [0, 4, 0], "material": "mirror"},
    {"type": "sphere", "center": [0, 0.8, 0], "radius": 0.8, "material": "glass"}]})";

TEST(Layers, LightGroupsAreTheScenesAndEachSplitSumsToTheBeauty) {
    const std::string aovs = std::string(kLightPaths).insert(1, "\"light_groups\", ");
    const Rendered r = renderText(kGroupScene, {"output.aovs=" + aovs});
    EXPECT_EQ(r.film->lightGroups(), (std::vector<std::string>{"key", "fill", "point_3"}));
    expectSumsToBeauty(*r.film,
                       {Aov::DiffuseDirect, Aov::SpecularDirect, Aov::Reflection, Aov::Transmission, Aov::Emission},
                       false, "light paths");
    expectSumsToBeauty(*r.film, {Aov::LightGroups}, true, "light groups");
    // Every class and every group is present somewhere in this scene.
    for (Aov aov : {Aov::DiffuseDirect, Aov::SpecularDirect, Aov::Reflection, Aov::Transmission, Aov::Emission}) {
        double total = 0;
        for (int y = 0; y < 36; ++y)
            for (int x = 0; x < 48; ++x) total += layerColor(*r.film, aov, 0, x, y).luminance();
        EXPECT_GT(total, 0.0) << aovInfo(aov).name;
    }
    for (int g = 0; g < 3; ++g) {
        double total = 0;
        for (int y = 0; y < 36; ++y)
            for (int x = 0; x < 48; ++x) total += layerColor(*r.film, Aov::LightGroups, g, x, y).luminance();
        EXPECT_GT(total, 0.0) << r.film->lightGroups()[size_t(g)];
    }
}

TEST(Layers, AGroupNameMustBeALayerName) {
    std::string text = kGroupScene;
    text.replace(text.find("\"fill\""), 6, "\"fill.1\"");
    try {
        renderText(text);
        FAIL() << "no error";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("/lights/2/group"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("letters, digits and _"), std::string::npos) << e.what();
    }
}

// The floor, an occluder and one light of the shadow tests' set-up (support/shadow_setup.h).
using namespace shadow_setup;

std::string shadowScene(const std::string& material, const std::string& sampling) {
    return R"({
      "film": {"width": 64, "height": 64},
      "camera": {"position": [0, 0.9, 0], "look_at": [0, 0, 0], "up": [0, 0, 1], "vfov": 90},
      "render": {"spp": 4, "shadow_samples": )" + sampling + R"(},
      "materials": {"m": )" + material + R"(},
      "output": {"aovs": ["shadow"]},
      "lights": [{"type": "quad", "corner": [-3.3, 4, -0.3], "edge_u": [0.6, 0, 0], "edge_v": [0, 0, 0.6],
                  "radiance": 100, "group": "sun"}],
      "objects": [
        {"type": "quad", "corner": [-10, 0, -10], "edge_u": [0, 0, 20], "edge_v": [20, 0, 0], "material": "m"},
        {"type": "quad", "corner": [-0.9, 1, -0.3], "edge_u": [0.3, 0, 0], "edge_v": [0, 0, 0.6], "material": "m"}]})";
}

// Lit: every shadow ray of every sample reaches the light, so shadowed = unshadowed bit for bit
// and the matte is exactly 0. Umbra: none does, the matte is exactly 1. With the ratio
// estimator the unshadowed light of a matte floor is Lambert's closed form (no noise): within
// the 1 % a pixel's jitter changes E by, in the umbra as in the open.
void expectShadowMatte(const std::string& material, const std::string& sampling, bool closedForm) {
    const Rendered r = renderText(shadowScene(material, sampling));
    ASSERT_EQ(r.film->lightGroups(), std::vector<std::string>{"sun"});
    const PerspectiveCamera camera(r.scene.camera, kSize, kSize);
    const auto [whole, umbra] = quadShadow(kQuadLight);
    const std::vector<Vec3d>& quad = kQuadLightCorners;
    int umbraPixels = 0, litPixels = 0, penumbraPixels = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const Rect f = footprint(camera, x, y);
            const float matte = layerValue(*r.film, Aov::Shadow, 0, 6, x, y);
            const Color unshadowed(layerValue(*r.film, Aov::Shadow, 0, 3, x, y),
                                   layerValue(*r.film, Aov::Shadow, 0, 4, x, y),
                                   layerValue(*r.film, Aov::Shadow, 0, 5, x, y));
            const double E = 100 * polygonProjectedSolidAngle(floorPoint(camera, x + 0.5, y + 0.5), {0, 1, 0}, quad);
            if (umbra.contains(f)) {
                EXPECT_EQ(matte, 1.0f) << "umbra pixel " << x << "," << y;
                EXPECT_EQ(layerValue(*r.film, Aov::Shadow, 0, 1, x, y), 0.0f);
                if (closedForm) {
                    EXPECT_NEAR(unshadowed.g, 0.5 / M_PI * E, 0.01 * 0.5 / M_PI * E) << x << "," << y;
                }
                ++umbraPixels;
            } else if (whole.disjoint(f)) {
                EXPECT_EQ(matte, 0.0f) << "lit pixel " << x << "," << y;
                EXPECT_EQ(layerValue(*r.film, Aov::Shadow, 0, 1, x, y), unshadowed.g);
                ++litPixels;
            } else if (whole.contains(f) && umbra.disjoint(f)) {
                EXPECT_GT(matte, 0.0f) << "penumbra pixel " << x << "," << y;
                EXPECT_LT(matte, 1.0f) << "penumbra pixel " << x << "," << y;
                ++penumbraPixels;
            }
        }
    EXPECT_GT(umbraPixels, 30);
    EXPECT_GT(litPixels, 1000);
    EXPECT_GT(penumbraPixels, 100);
}

TEST(Layers, ShadowMatteIsZeroWhereLitAndOneInUmbra) {
    expectShadowMatte(R"({"type": "matte", "color": 0.5})", R"({"min": 64, "max": 64})", false);
}

TEST(Layers, ShadowMatteOfPlasticUnderTheRatioEstimatorHasAClosedFormUnshadowedLight) {
    expectShadowMatte(R"({"type": "matte", "color": 0.5})", R"({"min": 16, "max": 16}, "estimator": "ratio")",
                      true);
    expectShadowMatte(R"({"type": "plastic", "color": 0.5, "specular": 0.2, "exponent": 8})",
                      R"({"min": 16, "max": 16}, "estimator": "ratio")", false);
}

// The EXR carries every layer under its documented layer.channel name, in the table's type.
TEST(Layers, ExrChannelsAreNamedByLayer) {
    const Rendered r = renderText(kGroupScene, {"film.width=8", "film.height=6", std::string("output.aovs=") +
                                                                                      R"(["emission", "light_groups", "shadow"])"});
    const std::string path = ::testing::TempDir() + "layers_test.exr";
    writeExr(path, *r.film, ImageMetadata(), ExrOptions());
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in) << OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<std::string> names(spec.channelnames.begin(), spec.channelnames.end());
    for (const char* expected :
         {"R", "G", "B", "A", "emission.R", "emission.G", "emission.B", "light_key.R", "light_fill.G", "light_point_3.B",
          "shadowed_key.R", "unshadowed_fill.B", "shadow_point_3.Y"})
        EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
    EXPECT_EQ(names.size(), 4u + 3u + 3u * (3u + 7u));
    for (int c = 0; c < spec.nchannels; ++c) EXPECT_EQ(spec.channelformat(c), OIIO::TypeDesc::HALF) << names[size_t(c)];
    std::vector<float> pixels(size_t(spec.width * spec.height * spec.nchannels));
    ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()));
    const int lightKeyR = int(std::find(names.begin(), names.end(), "light_key.R") - names.begin());
    const float expected = layerColor(*r.film, Aov::LightGroups, 0, 3, 2).r;
    EXPECT_NEAR(pixels[size_t((2 * spec.width + 3) * spec.nchannels + lightKeyR)], expected, expected * 1e-3 + 1e-6);
    in->close();
    std::remove(path.c_str());
}

}  // namespace
}  // namespace penumbra
