// The scene parser's promises: syntax errors carry file:line:column; meaning errors carry the
// key path and what is allowed; unknown keys, non-finite numbers, negative sizes, zero-area
// lights, missing files and unknown material names are all caught at load; overrides apply.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "geometry/parallelogram.h"
#include "geometry/triangle_mesh.h"
#include "materials/phong_lobe.h"
#include "scene/loader.h"

namespace penumbra {
namespace {

// The error of loading `text` as "test.json". Meaning errors read "test.json:L:C: /key/path: …";
// with `keepPosition` false the ":L:C" is dropped, for checks of the path and the words
// (Parser.MeaningErrorsHaveLineAndColumn checks positions).
std::string loadError(const std::string& text, const std::vector<std::string>& overrides = {}, bool keepPosition = false) {
    try {
        loadSceneFromText(text, "test.json", PENUMBRA_SOURCE_DIR "/scenes", overrides);
    } catch (const SceneError& e) {
        std::string what = e.what();
        const size_t path = what.find(": /");
        const size_t colon = what.find(':');
        if (!keepPosition && path != std::string::npos && colon < path) what.erase(colon, path - colon);
        return what;
    }
    return "(no error)";
}

// Every object type, as an unknown type's message lists them.
const std::string kObjectTypes =
    "\"cone\", \"cone_set\", \"cylinder\", \"cylinder_set\", \"disk\", \"disk_set\", \"instance\", \"instance_set\", "
    "\"mesh\", \"quad\", \"sphere\", \"sphere_set\"";

TEST(Parser, MinimalSceneHasDocumentedDefaults) {
    const LoadedScene s = loadSceneFromText("{}", "empty.json", ".");
    EXPECT_EQ(s.film.width, 640);
    EXPECT_EQ(s.film.height, 480);
    EXPECT_EQ(s.film.window, (PixelBounds{0, 640, 0, 480}));
    EXPECT_EQ(s.render.spp, 16);
    EXPECT_EQ(s.render.maxDepth, 8);
    EXPECT_EQ(s.render.seed, 0u);
    EXPECT_EQ(s.render.shadow.minSamples, 8);
    EXPECT_EQ(s.render.shadow.maxSamples, 8);
    EXPECT_FLOAT_EQ(s.render.shadow.tolerance, 0.05f);
    EXPECT_EQ(s.output.path, "empty.exr");
    EXPECT_EQ(s.output.aovs, 0u);
    EXPECT_EQ(s.output.exr.compression, "zip");
    EXPECT_FLOAT_EQ(s.camera.vfovDegrees, 40);
}

TEST(Parser, TablesAndStructsAgreeOnDefaults) {
    // The parameter tables give an empty scene its settings; the structs' own initialisers are
    // what code that builds settings directly (tests, benchmarks) gets. They must not drift.
    const LoadedScene s = loadSceneFromText("{}", "empty.json", ".");
    const RenderSettings r;
    EXPECT_EQ(s.render.spp, r.spp);
    EXPECT_EQ(s.render.maxDepth, r.maxDepth);
    EXPECT_EQ(s.render.throughputCutoff, r.throughputCutoff);
    EXPECT_EQ(s.render.seed, r.seed);
    EXPECT_EQ(s.render.tileSize, r.tileSize);
    EXPECT_EQ(s.render.shadow.minSamples, r.shadow.minSamples);
    EXPECT_EQ(s.render.shadow.maxSamples, r.shadow.maxSamples);
    EXPECT_EQ(s.render.shadow.tolerance, r.shadow.tolerance);
    EXPECT_EQ(s.render.shadow.ratioEstimator, r.shadow.ratioEstimator);
    EXPECT_EQ(s.render.lightSampling, r.lightSampling);
    EXPECT_EQ(s.render.cameraSampling, r.cameraSampling);
    EXPECT_EQ(s.render.adaptive.enabled, r.adaptive.enabled);
    EXPECT_EQ(s.render.shapeStorage, r.shapeStorage);
    const LoadedScene a = loadSceneFromText(R"({"render": {"adaptive": {}}})", "a.json", ".");
    EXPECT_EQ(a.render.adaptive.maxSpp, r.adaptive.maxSpp);
    EXPECT_EQ(a.render.adaptive.targetError, r.adaptive.targetError);
    const CameraDesc c;
    EXPECT_EQ(s.camera.position, c.position);
    EXPECT_EQ(s.camera.lookAt, c.lookAt);
    EXPECT_EQ(s.camera.up, c.up);
    EXPECT_EQ(s.camera.vfovDegrees, c.vfovDegrees);
    const FilmSettings f;
    EXPECT_EQ(s.film.width, f.width);
    EXPECT_EQ(s.film.height, f.height);
    const OutputSettings o;
    EXPECT_EQ(s.output.exr.compression, o.exr.compression);
    EXPECT_EQ(s.output.exr.beautyFormat, o.exr.beautyFormat);
    EXPECT_EQ(s.output.display, o.display);
    EXPECT_EQ(s.output.view, o.view);
}

TEST(Parser, TyposOfKeysAndValuesGetADidYouMean) {
    EXPECT_EQ(loadError(R"({"objects": [{"type": "sphere", "center": [0,0,0], "raduis": 1}]})"),
              "test.json: /objects/0/raduis: unknown key \"raduis\" (did you mean \"radius\"?) (\"radius\" is required here)");
    EXPECT_EQ(loadError(R"({"objects": [{"type": "sphre"}]})"),
              "test.json: /objects/0/type: unknown value \"sphre\" (did you mean \"sphere\"?); allowed: " + kObjectTypes);
    EXPECT_EQ(loadError(R"({"render": {"estimator": "ratoi"}})"),
              "test.json: /render/estimator: unknown value \"ratoi\" (did you mean \"ratio\"?); allowed: "
              "\"monte_carlo\" or \"ratio\"");
    // The typo is the unknown key, not a known one that happens to be as close to the missing one.
    EXPECT_EQ(loadError(R"({"objects": [{"type": "quad", "corner": [0,0,0], "edge_u": [1,0,0], "edge_w": [0,0,1]}]})"),
              "test.json: /objects/0/edge_w: unknown key \"edge_w\" (did you mean \"edge_v\"?) (\"edge_v\" is required here)");
}

TEST(Parser, OnlyFormatVersionOneIsRead) {
    EXPECT_EQ(loadSceneFromText(R"({"version": 1})", "v.json", ".").film.width, 640);
    EXPECT_EQ(loadError(R"({"version": 2})"), "test.json: /version: expected an integer 1…1, got 2");
}

// The camera's checks run in double, as its frame is built: a position 1e20 away from look_at
// or one 1e-30 away is a valid camera, and a coincident look_at is blamed on look_at, not on up.
TEST(Parser, CameraChecksBlameTheKeyAtFault) {
    // |forward|² of 1e18 overflows a float, not the double it is checked in.
    EXPECT_EQ(loadSceneFromText(R"({"camera": {"position": [1e18, 0, 0], "look_at": [0, 0, 0]}})", "c.json", ".").camera.position.x,
              1e18f);
    // Beyond Embree's largest ray origin (it would assert on the first camera ray).
    EXPECT_EQ(loadError(R"({"camera": {"position": [1e20, 0, 0], "look_at": [0, 0, 0]}})"),
              "test.json: /camera/position: a coordinate is beyond ±1.8e18, the largest ray origin Embree handles");
    EXPECT_EQ(loadSceneFromText(R"({"camera": {"position": [0, 0, 0], "look_at": [0, 0, 1e-30]}})", "c.json", ".").camera.lookAt.z,
              1e-30f);
    EXPECT_EQ(loadError(R"({"camera": {"position": [1, 2, 3], "look_at": [1, 2, 3]}})"),
              "test.json: /camera/look_at: look_at must differ from position");
    EXPECT_EQ(loadError(R"({"camera": {"position": [0, 0, 0], "look_at": [0, 5, 0], "up": [0, 2, 0]}})"),
              "test.json: /camera/up: up must not be zero or parallel to the viewing direction");
}

TEST(Parser, NullMeansTheDefault) {
    const LoadedScene s = loadSceneFromText(R"({"render": {"spp": null}, "film": {"crop_window": null}})", "n.json", ".");
    EXPECT_EQ(s.render.spp, 16);
    EXPECT_EQ(s.film.window, (PixelBounds{0, 640, 0, 480}));
}

TEST(Parser, NumbersMustFitTheFloatTheyBecome) {
    EXPECT_NE(loadError(R"({"camera": {"position": [0, 1e39, 0]}})").find("/camera/position/1: 1e39 is too large"),
              std::string::npos);
    EXPECT_NE(loadError(R"({"camera": {"vfov": 1e-45}})").find("/camera/vfov: 1e-45 is too close to 0"), std::string::npos);
    EXPECT_NE(loadError(R"({"lights": [{"type": "point", "position": [0,1,0], "intensity": 1e308}]})")
                  .find("/lights/0/intensity: 1e308 is too large"),
              std::string::npos);
}

TEST(Parser, SyntaxErrorHasLineAndColumn) {
    const std::string text = "{\n  \"film\": {\"width\": 64,}\n}";
    const std::string e = loadError(text);
    EXPECT_EQ(e.rfind("test.json:2:24: ", 0), 0u) << e;  // column 24 is the "}" after the comma
    EXPECT_NE(e.find("syntax error"), std::string::npos) << e;
}

TEST(Parser, MeaningErrorsHaveLineAndColumn) {
    // The value's line and column (1-based; a container's opening bracket, a number's first digit).
    const std::string text = "{\n  \"film\": {\"width\": 64},\n  \"camera\": {\"vfov\": 400}\n}";
    EXPECT_EQ(loadError(text, {}, true), "test.json:3:22: /camera/vfov: expected a number in (0, 180), got 400");
    EXPECT_EQ(loadError("{\"render\": {\"spp\": 4}}", {"render.spp=0"}, true),
              "test.json (--set render.spp=0): /render/spp: expected an integer 1…1048576, got 0");
    const std::string objects = "{\"objects\": [\n {\"type\": \"sphere\", \"center\": [0,0,0], \"radius\": 1},\n"
                                " {\"type\": \"sphere\", \"center\": [0,0,0],\n  \"radius\": -1}]}";
    EXPECT_EQ(loadError(objects, {}, true), "test.json:4:13: /objects/1/radius: expected a number > 0, got -1");
}

TEST(Parser, CommentsAreAllowed) {
    const LoadedScene s = loadSceneFromText("{ // a comment\n \"film\": {\"width\": 32 /* inline */}}", "c.json", ".");
    EXPECT_EQ(s.film.width, 32);
}

TEST(Parser, UnknownKeyNamesPathAndAllowedKeys) {
    const std::string e = loadError(R"({"render": {"sppp": 4}})");
    EXPECT_EQ(e, "test.json: /render/sppp: unknown key \"sppp\" (did you mean \"spp\"?); allowed here: \"spp\", \"spp_split\", "
                 "\"max_depth\", \"throughput_cutoff\", \"specular_splits\", \"seed\", \"tile_size\", \"tile_order\", \"partitioner\", "
                 "\"shadow_samples\", \"light_sampling\", "
                 "\"estimator\", \"camera_sampling\", \"adaptive\", \"target_error\", \"max_spp\", \"shape_storage\"");
}

TEST(Parser, UnknownTopLevelKey) {
    EXPECT_NE(loadError(R"({"objetcs": []})").find("test.json: /objetcs: unknown key \"objetcs\""), std::string::npos);
}

TEST(Parser, WrongTypeAndRange) {
    EXPECT_EQ(loadError(R"({"film": {"width": -3}})"), "test.json: /film/width: expected an integer 1…65536, got -3");
    EXPECT_EQ(loadError(R"({"film": {"width": 64.5}})"), "test.json: /film/width: expected an integer 1…65536, got 64.5");
    EXPECT_EQ(loadError(R"({"render": {"spp": "many"}})"), "test.json: /render/spp: expected an integer 1…1048576, got \"many\"");
    EXPECT_EQ(loadError(R"({"camera": {"vfov": 180}})"), "test.json: /camera/vfov: expected a number in (0, 180), got 180");
}

TEST(Parser, NonFiniteNumberIsRejected) {
    // JSON has no NaN literal; an overflowing literal is the way a non-finite number gets in.
    const std::string e = loadError("{\"camera\":\n {\"position\": [0, 1e999, 0]}}");
    EXPECT_EQ(e, "test.json:2:19: number out of range (not a finite double)");
}

TEST(Parser, ZeroAreaLightIsRejected) {
    const std::string e = loadError(
        R"({"lights": [{"type": "quad", "corner": [0,3,0], "edge_u": [1,0,0], "edge_v": [2,0,0], "radiance": 1}]})");
    EXPECT_EQ(e, "test.json: /lights/0/edge_v: edge_u × edge_v is zero (parallel or zero-length edges): a quad needs a "
                 "positive area");
}

// A quad light 1e17 wide: |eu × ev|² overflows a float, its area (1e34) does not. One whose corner
// overflows, or reaches beyond what Embree handles, is refused as such, not as "zero area".
TEST(Parser, LargeQuadsKeepTheirAreaOrAreRefusedForTheirSize) {
    const LoadedScene s = loadSceneFromText(
        R"({"lights": [{"type": "quad", "corner": [0,1e18,0], "edge_u": [1e17,0,0], "edge_v": [0,0,1e17], "radiance": 5}]})",
        "q.json", ".");
    ASSERT_EQ(s.scene.lights.size(), 1u);
    EXPECT_EQ(loadError(R"({"lights": [{"type": "quad", "corner": [3e38,4,0], "edge_u": [3e38,0,0], "edge_v": [0,0,1], "radiance": 1}]})"),
              "test.json: /lights/0/corner: a corner of the quad (corner + edge_u + edge_v …) is beyond ±1.8e18, the largest "
              "coordinate Embree handles");
    const Parallelogram wide{Vec3(0, 0, 0), Vec3(1e17f, 0, 0), Vec3(0, 0, 1e17f)};
    EXPECT_FLOAT_EQ(wide.area(), 1e34f);
    EXPECT_EQ(wide.normal(), Vec3(0, -1, 0));
}

TEST(Parser, NegativeRadianceIsRejected) {
    const std::string e = loadError(
        R"({"lights": [{"type": "point", "position": [0,3,0], "intensity": [1,-1,1]}]})");
    EXPECT_EQ(e, "test.json: /lights/0/intensity: colour channels must be ≥ 0, got [1,-1,1]");
}

TEST(Parser, UnknownTypeListsTypes) {
    const std::string e = loadError(R"({"objects": [{"type": "teapot"}]})");
    EXPECT_EQ(e, "test.json: /objects/0/type: unknown value \"teapot\"; allowed: " + kObjectTypes);
}

TEST(Parser, UnknownMaterialListsMaterials) {
    const std::string e = loadError(R"({"materials": {"white": {"type": "matte"}},
        "objects": [{"type": "quad", "corner": [0,0,0], "edge_u": [1,0,0], "edge_v": [0,0,1], "material": "whte"}]})");
    EXPECT_EQ(e, "test.json: /objects/0/material: unknown material \"whte\" (did you mean \"white\"?); defined in "
                 "\"materials\": \"white\"");
}

TEST(Parser, AlbedoAboveOneIsRejected) {
    const std::string e = loadError(R"({"materials": {"m": {"type": "matte", "color": [0.5, 1.5, 0.5]}}})");
    EXPECT_EQ(e, "test.json: /materials/m/color: colour channels must be in [0, 1], got [0.5,1.5,0.5]");
}

TEST(Parser, MissingMeshFile) {
    const std::string e = loadError(R"({"objects": [{"type": "mesh", "file": "no/such.obj"}]})");
    EXPECT_NE(e.find("test.json: /objects/0/file: "), std::string::npos) << e;
    EXPECT_NE(e.find("no such file"), std::string::npos) << e;
}

TEST(Parser, MissingRequiredKey) {
    EXPECT_EQ(loadError(R"({"lights": [{"type": "point", "position": [0,1,0]}]})"),
              "test.json: /lights/0: missing required key \"intensity\"");
}

TEST(Parser, ShadowSamplesRoundedToEvenAndOrdered) {
    const LoadedScene s =
        loadSceneFromText(R"({"render": {"shadow_samples": {"min": 3, "max": 9, "tolerance": 0.1}}})", "s.json", ".");
    EXPECT_EQ(s.render.shadow.minSamples, 4);
    EXPECT_EQ(s.render.shadow.maxSamples, 10);
    EXPECT_NE(loadError(R"({"render": {"shadow_samples": {"min": 16, "max": 8}}})").find("must be >= min"),
              std::string::npos);
}

TEST(Parser, CropWindowFollowsPbrtRounding) {
    const LoadedScene s = loadSceneFromText(R"({"film": {"width": 10, "height": 10, "crop_window": [0.25, 0.75, 0, 0.5]}})",
                                            "c.json", ".");
    EXPECT_EQ(s.film.window, (PixelBounds{3, 8, 0, 5}));
    EXPECT_NE(loadError(R"({"film": {"crop_window": [0.5, 0.25, 0, 1]}})").find("/film/crop_window"), std::string::npos);
    EXPECT_NE(loadError(R"({"film": {"width": 8, "pixel_bounds": [0, 9, 0, 1]}})").find("0 <= x0 < x1 <= 8"),
              std::string::npos);
}

TEST(Parser, TilesAreBandsOfRowsThatCoverTheWindow) {
    // 10 rows in 4 bands: rows ⌊i·10/4⌋ …, i.e. 0–1, 2–4, 5–6, 7–9.
    const int starts[] = {0, 2, 5, 7, 10};
    for (int i = 0; i < 4; ++i) {
        const LoadedScene s = loadSceneFromText(R"({"film": {"width": 6, "height": 10}})", "t.json", ".",
                                                {"film.tile=[" + std::to_string(i) + ",4]"});
        EXPECT_EQ(s.film.window, (PixelBounds{0, 6, starts[i], starts[i + 1]})) << i;
        EXPECT_EQ(s.film.tile.index, i);
        EXPECT_EQ(s.film.tile.count, 4);
        EXPECT_EQ(s.film.tile.window, (PixelBounds{0, 6, 0, 10}));
    }
    // A tile of a crop is a band of the crop.
    const LoadedScene crop = loadSceneFromText(R"({"film": {"width": 6, "height": 10, "pixel_bounds": [1, 5, 2, 8]}})",
                                               "t.json", ".", {"film.tile=[1,3]"});
    EXPECT_EQ(crop.film.window, (PixelBounds{1, 5, 4, 6}));
    EXPECT_EQ(crop.film.tile.window, (PixelBounds{1, 5, 2, 8}));
    EXPECT_EQ(loadError(R"({"film": {"height": 4}})", {"film.tile=[0,5]"}),
              "test.json (--set film.tile=[0,5]): /film/tile: expected [i, n] with 0 <= i < n <= 4 (the window's rows: a tile is at least one row)");
    EXPECT_NE(loadError("{}", {"film.tile=[2,2]"}).find("0 <= i < n"), std::string::npos);
    EXPECT_NE(loadError("{}", {"film.tile=[0.5,2]"}).find("expected [i, n], two whole numbers"), std::string::npos);
}

TEST(Parser, SppSplitNeedsFixedSampling) {
    const LoadedScene s = loadSceneFromText(R"({"render": {"spp": 8}})", "s.json", ".", {"render.spp_split=[2,3]"});
    EXPECT_EQ(s.render.splitPart, 2);
    EXPECT_EQ(s.render.splitParts, 3);
    EXPECT_EQ(loadError(R"({"render": {"spp": 4}})", {"render.spp_split=[0,5]"}),
              "test.json (--set render.spp_split=[0,5]): /render/spp_split: expected [k, K] with 0 <= k < K <= spp (4)");
    EXPECT_EQ(loadError(R"({"render": {"adaptive": {}}})", {"render.spp_split=[0,2]"}),
              "test.json (--set render.spp_split=[0,2]): /render/spp_split: spp_split cannot be combined with render.adaptive");
}

TEST(Parser, SceneHashIgnoresWhichPartAndWhereItGoes) {
    const std::string text = R"({"film": {"width": 8, "height": 8}})";
    auto hash = [&](const std::vector<std::string>& overrides) {
        return loadSceneFromText(text, "h.json", ".", overrides).sceneHash;
    };
    const uint64_t whole = hash({});
    EXPECT_EQ(hash({"film.tile=[1,4]", "render.spp_split=[0,2]", "output.path=\"x.exr\"", "film.pixel_bounds=[0,4,0,4]"}),
              whole);
    EXPECT_EQ(hash({"output={\"path\": \"y.exr\"}", "film.crop_window=[0,0.5,0,1]"}), whole);
    EXPECT_NE(hash({"render.spp=4"}), whole);
    EXPECT_NE(hash({"camera.vfov=30"}), whole);
    EXPECT_NE(loadSceneFromText(R"({"film": {"width": 8, "height": 9}})", "h.json", ".").sceneHash, whole);
}

TEST(Parser, OverridesApplyBeforeValidation) {
    const LoadedScene s = loadSceneFromText(R"({"render": {"spp": 4}, "lights": [{"type": "point", "position": [0,1,0], "intensity": 1}]})",
                                            "o.json", ".",
                                            {"render.spp=64", "output.path=out/x.exr", "lights.0.intensity=[2,3,4]",
                                             "output.aovs=[\"depth\",\"samples\"]"});
    EXPECT_EQ(s.render.spp, 64);
    EXPECT_EQ(s.output.path, "out/x.exr");
    EXPECT_TRUE(hasAov(s.output.aovs, Aov::Depth));
    EXPECT_TRUE(hasAov(s.output.aovs, Aov::Samples));
    EXPECT_FALSE(hasAov(s.output.aovs, Aov::Normal));
    EXPECT_NE(loadError("{}", {"render.spp=0"}).find("/render/spp"), std::string::npos);
    EXPECT_NE(loadError("{}", {"nonsense"}).find("expected key.path=value"), std::string::npos);
}

TEST(Parser, TextureErrorsNameTheKey) {
    EXPECT_EQ(loadError(R"({"materials": {"m": {"type": "matte", "color": {"texture": "granite"}}}})"),
              "test.json: /materials/m/color/texture: unknown value \"granite\"; allowed: \"checker\", \"marble\", "
              "\"noise\", \"turbulence\", \"wood\"");
    EXPECT_NE(loadError(R"({"materials": {"m": {"type": "matte", "color": {"texture": "marble", "octave": 3}}}})")
                  .find("/materials/m/color/octave: unknown key \"octave\""),
              std::string::npos);
    EXPECT_NE(loadError(R"({"materials": {"m": {"type": "matte", "color": {"texture": "noise", "persistence": 2}}}})")
                  .find("/materials/m/color/persistence: expected a number in [0, 1], got 2"),
              std::string::npos);
    EXPECT_NE(loadError(R"({"materials": {"m": {"type": "matte", "bump": {"texture": "noise", "colors": [0, 1]}}}})")
                  .find("/materials/m/bump/colors: unknown key"),
              std::string::npos);
}

TEST(Parser, ScalarParametersTakeTextures) {
    const LoadedScene s = loadSceneFromText(
        R"({"materials": {"p": {"type": "plastic", "color": 0.5, "specular": 0.1,
            "exponent": {"texture": "checker", "values": [10, 200]}}}})", "t.json", ".");
    ASSERT_EQ(s.scene.materials.size(), 1u);
    // The plastic's lobes are Lambert then Phong; the Phong lobe carries the textured exponent.
    auto exponentAt = [&](const Vec3& pObject) {
        SurfaceHit hit;
        hit.pObject = pObject;
        hit.ns = hit.wo = {0, 0, 1};
        Bsdf bsdf;
        s.scene.materials[0]->bsdf(hit, bsdf);
        return dynamic_cast<const PhongLobe&>(bsdf.lobe(1)).exponent();
    };
    EXPECT_FLOAT_EQ(exponentAt({0.5f, 0.5f, 0.5f}), 10.0f);
    EXPECT_FLOAT_EQ(exponentAt({1.5f, 0.5f, 0.5f}), 200.0f);
    EXPECT_NE(loadError(R"({"materials": {"g": {"type": "glass", "ior": {"texture": "noise", "values": [1.5, 1000]}}}})")
                  .find("/materials/g/ior/values/1: expected a number in [0.001, 100], got 1000"),
              std::string::npos);
    EXPECT_NE(loadError(R"({"materials": {"g": {"type": "glass", "ior": {"texture": "noise"}}}})")
                  .find("/materials/g/ior: missing required key \"values\""),
              std::string::npos);
}

TEST(Parser, ShapeErrorsNameTheKey) {
    EXPECT_EQ(loadError(R"({"objects": [{"type": "cylinder", "base": [0,0,0], "top": [0,0,0], "radius": 1}]})"),
              "test.json: /objects/0/top: top must differ from base (the axis would have no direction)");
    EXPECT_EQ(loadError(R"({"objects": [{"type": "sphere", "center": [0,0,0], "radius": -2}]})"),
              "test.json: /objects/0/radius: expected a number > 0, got -2");
    EXPECT_EQ(loadError(R"({"objects": [{"type": "cone", "base": [0,0,0], "top": [0,1,0], "base_radius": 0, "top_radius": 0}]})"),
              "test.json: /objects/0/top_radius: base_radius and top_radius cannot both be 0");
    EXPECT_EQ(loadError(R"({"objects": [{"type": "disk", "center": [0,0,0], "normal": [0,0,0], "radius": 1}]})"),
              "test.json: /objects/0/normal: the normal must not be zero");
}

TEST(Parser, PlasticMustConserveEnergy) {
    EXPECT_NE(loadError(R"({"materials": {"p": {"type": "plastic", "color": 0.8, "specular": 0.3}}})")
                  .find("/materials/p: color + specular must be <= 1"),
              std::string::npos);
}

TEST(Parser, MeshLoadsAndTransforms) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "penumbra_parser_test";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    const LoadedScene s = loadSceneFromText(
        R"({"objects": [{"type": "mesh", "file": "tri.obj", "transform": {"scale": 2, "rotate": {"axis": [0,0,1], "degrees": 90}, "translate": [10,0,0]}}]})",
        "m.json", dir.string());
    ASSERT_EQ(s.scene.geometries.size(), 1u);
    const auto& m = dynamic_cast<const TriangleMesh&>(*s.scene.geometries[0]);
    ASSERT_EQ(m.positions.size(), 3u);
    // (1,0,0) → scale 2 → (2,0,0) → rotate 90° about z → (0,2,0) → translate → (10,2,0).
    EXPECT_NEAR(m.positions[1].x, 10, 1e-5);
    EXPECT_NEAR(m.positions[1].y, 2, 1e-5);
    EXPECT_EQ(s.scene.materialNames[m.material], "(default)");
    std::ofstream(dir / "bad.obj") << "v 0 0 0\nf 1 2 3\n";
    EXPECT_NE(loadError(R"({"objects": [{"type": "mesh", "file": ")" + (dir / "bad.obj").string() + "\"}]}").find("/objects/0/file"),
              std::string::npos);
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace penumbra
