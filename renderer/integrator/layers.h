// The compositing layers of one pixel (image/film.h's interleaved buffer): the light-path AOVs,
// the light groups and the shadow layers, summed over the pixel's camera samples.
// A path adds its radiance with its weight so far (the product of its delta lobes' weights and
// of the absorption along it: what the beauty applies on the way back up the recursion), to:
//  - its path class: at the camera hit, the lobe type that reflected the light (diffuse or
//    specular direct) or emission for a light seen directly; past a delta bounce, that first
//    bounce's reflection or transmission, whatever the path meets later;
//  - the light group of the light the radiance came from;
//  - at the camera hit only, the group's shadowed and unshadowed direct light.
// The camera hits of the pixel's samples give the ids: position, material and object of the
// nearest one (the sample the depth AOV takes), and each material's and each object's share of
// the samples, ranked, for their Cryptomattes (a box filter: every sample weighs the same). The
// two Cryptomattes are one code path (CryptoLayout, CryptoCoverage); only the names differ.
// Every radiance term of the beauty lands in exactly one class and one group, so each set sums
// to the beauty (up to float rounding: the sums run in another order).
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

#include "image/film.h"
#include "integrator/direct_lighting.h"
#include "math/color.h"
#include "scene/render_scene.h"

namespace penumbra {

enum class PathClass { DiffuseDirect, SpecularDirect, Reflection, Transmission, Emission };

// One Cryptomatte layer: where its ranked pairs sit (-1: not written) and the id of each name.
struct CryptoLayout {
    int offset = -1;
    std::vector<float> ids;  // by material or object index, from the names

    bool any() const { return offset >= 0; }
};
CryptoLayout cryptoLayout(int offset, const std::vector<std::string>& names);

// A pixel's samples per name of one Cryptomatte layer: (index, samples), a few per pixel.
class CryptoCoverage {
  public:
    void add(int index);  // the sample's material or object; < 0 for none
    void clear() { counts_.clear(); }
    // The kCryptomatteRanks (id, coverage) pairs, largest coverage first (ties by index, so the
    // order is a function of the samples alone), zeros past the names present.
    void write(const CryptoLayout& layout, int spp, float* pairs);

  private:
    std::vector<std::pair<int, int>> counts_;
};

// Where each layer's first float sits among the film's layer values; -1 for a layer not written.
struct LayerLayout {
    static constexpr int kShadowFloats = 7;  // shadowed RGB, unshadowed RGB, the matte

    int pathClass[5] = {-1, -1, -1, -1, -1};
    int lightGroups = -1;  // group g's RGB at lightGroups + 3g
    int shadow = -1;       // group g's floats at shadow + kShadowFloats·g
    int position = -1, materialId = -1, objectId = -1;
    CryptoLayout cryptoMaterial, cryptoObject;
    size_t groups = 0;
    size_t floats = 0;

    LayerLayout(const Film& film, const RenderScene& scene);
    bool any() const { return floats > 0; }
    // Whether a layer names objects: then the tally's first hits need theirs (Accel::objectOf).
    bool objects() const { return objectId >= 0 || cryptoObject.any(); }
};

// One path's place in the layers: its weight so far and, past the camera hit, the class its
// first bounce chose.
struct LayerPath {
    Color weight{1.0f};
    int depth = 0;
    PathClass firstBounce = PathClass::Reflection;  // meaningful only at depth > 0
};

class LayerTally {
  public:
    // `lightGroup` maps each light to its group (RenderScene::lightGroup).
    LayerTally(const LayerLayout& layout, const std::vector<uint32_t>& lightGroup)
        : layout_(layout), lightGroup_(lightGroup), sums_(layout.floats), sample_(layout.floats),
          perLight_(lightGroup.size()) {}

    // The split estimateDirectLighting fills for this tally (unshadowed at the camera hit only).
    DirectSplit split(const LayerPath& path) { return {perLight_.data(), path.depth == 0 && layout_.shadow >= 0}; }

    void addEmission(const LayerPath& path, int light, const Color& Le);
    // A camera sample's hit: material and object -1 for a light (object -1 too when the layout
    // names no objects).
    void addFirstHit(float depth, const Vec3& p, int material, int object);
    // After estimateDirectLighting filled split(path).
    void addDirect(const LayerPath& path);

    // The end of a camera sample: its radiance joins the pixel's sums, unless the beauty dropped
    // the sample (not finite), so that the layers still sum to the beauty.
    void endSample(bool keep);
    void clear();
    // The pixel's layer values from its sums over `spp` samples; the matte from the averages.
    const std::vector<float>& average(int spp);

  private:
    void add(int offset, const Color& c) {
        if (offset < 0) return;
        sample_[size_t(offset)] += c.r;
        sample_[size_t(offset) + 1] += c.g;
        sample_[size_t(offset) + 2] += c.b;
    }
    int classOffset(const LayerPath& path, PathClass atCamera) const {
        return layout_.pathClass[int(path.depth == 0 ? atCamera : path.firstBounce)];
    }
    int groupOffset(int light, int base, int floatsPerGroup) const {
        return base < 0 ? -1 : base + floatsPerGroup * int(lightGroup_[size_t(light)]);
    }

    const LayerLayout& layout_;
    const std::vector<uint32_t>& lightGroup_;
    void writeIds(int spp);

    std::vector<float> sums_;    // over the pixel's samples
    std::vector<float> sample_;  // the current sample's radiance
    std::vector<LightSplit> perLight_;
    float nearestDepth_ = 0;
    Vec3 nearestP_;
    int nearestMaterial_ = -1, nearestObject_ = -1;
    CryptoCoverage materialCoverage_, objectCoverage_;
};

}  // namespace penumbra
