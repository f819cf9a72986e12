// Film: the rendered pixels of one image, scene-linear, before any file format.
// The full image (display window) is width × height; pixels are stored only for the data
// window [x0, x1) × [y0, y1) (the crop), row-major, top row first. Beauty is RGBA (alpha =
// fraction of camera samples that hit geometry). AOV buffers exist only when requested, so an
// unused AOV costs no memory. Each tile task writes only its own pixels: no locking.
// The compositing AOVs (light paths, light groups, shadow) live in one interleaved buffer of
// `layerFloats()` floats per pixel, in image/aov.h's table order, a per-light-group AOV once
// per group in the scene's group order (the layout is layerOffset's).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image/cryptomatte.h"
#include "math/color.h"
#include "math/transform.h"
#include "math/vec3.h"

namespace penumbra {

enum class Aov : uint32_t {
    Depth = 1u << 0,    // "Z": camera-space depth of the nearest sample hit, +inf for none
    Normal = 1u << 1,   // "N.X,N.Y,N.Z": world-space shading normal, sample average
    Albedo = 1u << 2,   // "albedo.R,G,B": material albedo, sample average
    Samples = 1u << 3,  // "samples.Y": shadow rays per camera sample, pixel average
    Spp = 1u << 4,      // "spp.Y": camera samples taken in the pixel (varies with adaptive sampling)
    Error = 1u << 5,    // "error.Y": standard error of the pixel's luminance estimate
    Cost = 1u << 6,     // "cost.Y": seconds the render thread spent on the pixel
    // Compositing layers (interleaved buffer): radiance split by the path's first scattering.
    DiffuseDirect = 1u << 7,   // direct light through diffuse lobes at the first hit
    SpecularDirect = 1u << 8,  // direct light through glossy (Phong) lobes at the first hit
    Reflection = 1u << 9,      // everything seen through a delta reflection at the first hit
    Transmission = 1u << 10,   // everything seen through a refraction at the first hit
    Emission = 1u << 11,       // lights seen directly
    LightGroups = 1u << 12,    // the beauty per light group
    Shadow = 1u << 13,         // per light group: shadowed and unshadowed direct light, the matte
    Position = 1u << 14,       // "P.X,P.Y,P.Z": world-space position of the nearest sample's hit
    MaterialId = 1u << 15,     // "material_id.Y": the nearest hit's material index
    CryptoMaterial = 1u << 16, // Cryptomatte of the material names (image/cryptomatte.h)
    ObjectId = 1u << 17,       // "object_id.Y": the nearest hit's object index (RenderScene::objects)
    CryptoObject = 1u << 18,   // Cryptomatte of the object names
};
using AovSet = uint32_t;
constexpr bool hasAov(AovSet set, Aov aov) { return (set & uint32_t(aov)) != 0; }

struct PixelBounds {
    int x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // half-open
    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
    bool operator==(const PixelBounds& o) const { return x0 == o.x0 && x1 == o.x1 && y0 == o.y0 && y1 == o.y1; }
};

// A render of one part of a window (`film.tile`, `penumbra --tile i/N`): band `index` of `count`
// bands of whole rows; count 0 when the render is not a tile. tileOf gives its rows.
struct FilmTile {
    int index = 0, count = 0;
    PixelBounds window;  // the window that was split: the full image, or the crop
};

// Rows y0 + ⌊index·h/count⌋ up to y0 + ⌊(index + 1)·h/count⌋ of `window` (h its height), its full
// width: the bands cover the window exactly, each of ⌊h/count⌋ or ⌈h/count⌉ rows. Needs
// 0 <= index < count <= h.
inline PixelBounds tileOf(const PixelBounds& window, int index, int count) {
    const long long h = window.height();
    return {window.x0, window.x1, window.y0 + int(h * index / count), window.y0 + int(h * (index + 1) / count)};
}

struct FilmPixel {
    Color rgb;
    float alpha = 0;
    float depth = 0;
    Vec3 normal;
    Color albedo;
    float samples = 0;
    float spp = 0;
    float error = 0;
    float cost = 0;
};

// Where one AOV's floats are: its first channel at `first`, consecutive pixels `stride` floats
// apart, further channels at first + 1, first + 2.
struct FilmChannels {
    const float* first;
    size_t stride;
};

class Film {
  public:
    Film(int fullWidth, int fullHeight, const PixelBounds& dataWindow, AovSet aovs,
         std::vector<std::string> lightGroups = {});
    // The bytes each pixel of a film with these AOVs (and light groups) holds (for estimates
    // before allocating).
    static size_t bytesPerPixel(AovSet aovs, size_t lightGroups = 0);

    int fullWidth() const { return fullWidth_; }
    int fullHeight() const { return fullHeight_; }
    const PixelBounds& dataWindow() const { return window_; }
    AovSet aovs() const { return aovs_; }
    const std::vector<std::string>& lightGroups() const { return lightGroups_; }

    // (x, y) in full-image pixel coordinates, inside the data window.
    void set(int x, int y, const FilmPixel& px);
    // Everything the film holds of pixel (x, y); AOVs it does not hold read as 0 (checkpoints).
    FilmPixel pixel(int x, int y) const;
    // The compositing layers' layerFloats() values of one pixel (only when there are any).
    void setLayers(int x, int y, const float* values);
    const float* layers(int x, int y) const { return &layers_[index(x, y) * layerFloats_]; }  // when there are any
    size_t layerFloats() const { return layerFloats_; }
    // Where a compositing AOV's first float sits in a pixel's layer values (group: its index
    // among lightGroups(), 0 for an AOV that is not per group); -1 when the film lacks it.
    int layerOffset(Aov aov, int group = 0) const;
    Color rgb(int x, int y) const { return rgb_[index(x, y)]; }
    float alpha(int x, int y) const { return alpha_[index(x, y)]; }

    // Planar channel buffers for writers, data-window sized; empty when the AOV is off.
    const std::vector<Color>& rgbBuffer() const { return rgb_; }
    const std::vector<float>& alphaBuffer() const { return alpha_; }
    const std::vector<float>& depthBuffer() const { return depth_; }
    const std::vector<Vec3>& normalBuffer() const { return normal_; }
    const std::vector<Color>& albedoBuffer() const { return albedo_; }
    const std::vector<float>& samplesBuffer() const { return samples_; }
    const std::vector<float>& sppBuffer() const { return spp_; }
    const std::vector<float>& errorBuffer() const { return error_; }
    const std::vector<float>& costBuffer() const { return cost_; }
    // Any AOV's buffer as strided floats (only for an AOV the film holds; group as for layerOffset).
    FilmChannels channels(Aov aov, int group = 0) const;

  private:
    size_t index(int x, int y) const { return size_t(y - window_.y0) * size_t(window_.width()) + size_t(x - window_.x0); }

    int fullWidth_, fullHeight_;
    PixelBounds window_;
    AovSet aovs_;
    std::vector<Color> rgb_;
    std::vector<float> alpha_;
    std::vector<float> depth_;
    std::vector<Vec3> normal_;
    std::vector<Color> albedo_;
    std::vector<float> samples_;
    std::vector<float> spp_;
    std::vector<float> error_;
    std::vector<float> cost_;
    std::vector<std::string> lightGroups_;
    size_t layerFloats_ = 0;
    std::vector<float> layers_;
};

// What the EXR header records about how an image was made.
struct ImageMetadata {
    std::string software;      // "Penumbra <version>"
    double renderSeconds = 0;
    int spp = 0;
    uint64_t seed = 0;
    Mat4 worldToCamera;        // column-vector convention; writers convert to the file's
    Mat4 worldToNDC;
    std::string sceneFile;
    uint64_t sceneHash = 0;              // LoadedScene::sceneHash: what the image is, not which part
    int sampleBegin = 0, sampleEnd = 0;  // the camera samples [begin, end) of the spp this image holds
    FilmTile tile;                       // which tile of which window, when a tile
    // Which tiles the image holds (scenes/README.md, "Interrupted renders"): tiles are numbered
    // in scanline order over the data window; `tilesDone` lists the rendered ones as ranges of
    // those numbers ("0-511,520"). An image is partial when fewer than tilesTotal are done.
    int tileSize = 0;
    size_t tilesTotal = 0;
    size_t tilesDoneCount = 0;
    std::string tilesDone;
    std::string interruptedBy;  // "SIGINT", "SIGTERM"; empty for a complete render
    // render.target_error: the relMSE asked for and the one estimated at the end (0: a fixed spp).
    double targetError = 0, estimatedRelMse = 0;
    std::vector<CryptomatteLayer> cryptomatte;  // the names behind each Cryptomatte layer written
};

enum class PixelFormat { Half, Float };

struct ExrOptions {
    PixelFormat beautyFormat = PixelFormat::Half;
    std::string compression = "zip";
    bool multiPart = false;  // one part per layer (the beauty first) instead of one part for all
};

}  // namespace penumbra
