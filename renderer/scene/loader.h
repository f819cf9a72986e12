// loadScene: reads a scene file (format v1, documented in scenes/README.md), applies
// command-line overrides, validates everything, and returns the flattened RenderScene with
// its camera, film, render and output settings. Any problem throws SceneError naming the
// file and either line:column (syntax) or the key path (meaning). Input paths (meshes)
// resolve against the scene file's folder; output paths against the working directory.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "camera/camera.h"
#include "image/film.h"
#include "scene/render_scene.h"

namespace penumbra {

struct FilmSettings {
    int width = 640;
    int height = 480;
    PixelBounds window;  // the data window to render (defaults to the full image)
    FilmTile tile;       // film.tile: window is then tile.index's band of tile.window
};

struct OutputSettings {
    std::string path;     // EXR
    std::string preview;  // PNG/JPEG, empty for none
    AovSet aovs = 0;
    ExrOptions exr;
    std::string display = "sRGB";
    std::string view = "Standard";
};

struct LoadedScene {
    std::string file;
    // A fingerprint of what the image is: the scene file's bytes and the overrides, less those
    // that only pick which part of it a render makes or where it is written (film.tile,
    // film.pixel_bounds, film.crop_window, render.spp_split, output.*). Files the scene refers to
    // (meshes, bulk .npy sets) are not included. Renders that may be merged have the same sceneHash.
    uint64_t sceneHash = 0;
    RenderScene scene;
    CameraDesc camera;
    FilmSettings film;
    RenderSettings render;
    OutputSettings output;
    std::vector<std::string> inputFiles;  // the files it read besides the scene file (meshes, .npy sets)
};

// `overrides` are "key.path=value" strings as given to --set, applied in order before
// validation; value is parsed as JSON when it is valid JSON, else taken as a string.
LoadedScene loadScene(const std::string& path, const std::vector<std::string>& overrides = {});

// The same from JSON text; `file` names it in messages, `baseDir` resolves relative paths.
LoadedScene loadSceneFromText(std::string_view text, const std::string& file, const std::string& baseDir,
                              const std::vector<std::string>& overrides = {});

}  // namespace penumbra
