#include "integrator/layers.h"

#include <algorithm>
#include <limits>

#include "image/cryptomatte.h"

namespace penumbra {

CryptoLayout cryptoLayout(int offset, const std::vector<std::string>& names) {
    CryptoLayout layout;
    layout.offset = offset;
    layout.ids.reserve(names.size());
    for (const std::string& name : names) layout.ids.push_back(cryptomatteId(name));
    return layout;
}

void CryptoCoverage::add(int index) {
    if (index < 0) return;
    for (auto& [i, samples] : counts_)
        if (i == index) {
            ++samples;
            return;
        }
    counts_.emplace_back(index, 1);
}

void CryptoCoverage::write(const CryptoLayout& layout, int spp, float* pairs) {
    std::sort(counts_.begin(), counts_.end(),
              [](const auto& a, const auto& b) { return a.second != b.second ? a.second > b.second : a.first < b.first; });
    for (size_t r = 0; r < size_t(kCryptomatteRanks); ++r) {
        const bool present = r < counts_.size();
        pairs[2 * r] = present ? layout.ids[size_t(counts_[r].first)] : 0.0f;
        pairs[2 * r + 1] = present ? float(counts_[r].second) / float(spp) : 0.0f;
    }
}

LayerLayout::LayerLayout(const Film& film, const RenderScene& scene)
    : groups(film.lightGroups().size()), floats(film.layerFloats()) {
    const Aov classes[5] = {Aov::DiffuseDirect, Aov::SpecularDirect, Aov::Reflection, Aov::Transmission, Aov::Emission};
    for (int k = 0; k < 5; ++k) pathClass[k] = film.layerOffset(classes[k]);
    lightGroups = film.layerOffset(Aov::LightGroups);
    shadow = film.layerOffset(Aov::Shadow);
    position = film.layerOffset(Aov::Position);
    materialId = film.layerOffset(Aov::MaterialId);
    objectId = film.layerOffset(Aov::ObjectId);
    // The names are made only for a layer written (a scene of 10⁶ instanced objects has 10⁶).
    if (const int at = film.layerOffset(Aov::CryptoMaterial); at >= 0)
        cryptoMaterial = cryptoLayout(at, scene.materialNames);
    if (const int at = film.layerOffset(Aov::CryptoObject); at >= 0)
        cryptoObject = cryptoLayout(at, scene.objects.all());
}

void LayerTally::endSample(bool keep) {
    for (size_t i = 0; i < sums_.size(); ++i) {
        if (keep) sums_[i] += sample_[i];
        sample_[i] = 0;
    }
}

void LayerTally::clear() {
    std::fill(sums_.begin(), sums_.end(), 0.0f);
    std::fill(sample_.begin(), sample_.end(), 0.0f);
    nearestDepth_ = std::numeric_limits<float>::infinity();
    nearestP_ = Vec3();
    nearestMaterial_ = -1;
    nearestObject_ = -1;
    materialCoverage_.clear();
    objectCoverage_.clear();
}

void LayerTally::addFirstHit(float depth, const Vec3& p, int material, int object) {
    if (depth < nearestDepth_) {
        nearestDepth_ = depth;
        nearestP_ = p;
        nearestMaterial_ = material;
        nearestObject_ = object;
    }
    if (layout_.cryptoMaterial.any()) materialCoverage_.add(material);
    if (layout_.cryptoObject.any()) objectCoverage_.add(object);
}

void LayerTally::writeIds(int spp) {
    if (layout_.position >= 0) {
        float* p = &sums_[size_t(layout_.position)];
        p[0] = nearestP_.x, p[1] = nearestP_.y, p[2] = nearestP_.z;
    }
    if (layout_.materialId >= 0) sums_[size_t(layout_.materialId)] = float(nearestMaterial_);
    if (layout_.objectId >= 0) sums_[size_t(layout_.objectId)] = float(nearestObject_);
    if (layout_.cryptoMaterial.any())
        materialCoverage_.write(layout_.cryptoMaterial, spp, &sums_[size_t(layout_.cryptoMaterial.offset)]);
    if (layout_.cryptoObject.any())
        objectCoverage_.write(layout_.cryptoObject, spp, &sums_[size_t(layout_.cryptoObject.offset)]);
}

void LayerTally::addEmission(const LayerPath& path, int light, const Color& Le) {
    const Color L = path.weight * Le;
    add(classOffset(path, PathClass::Emission), L);
    add(groupOffset(light, layout_.lightGroups, 3), L);
}

void LayerTally::addDirect(const LayerPath& path) {
    for (size_t l = 0; l < perLight_.size(); ++l) {
        const LightSplit& s = perLight_[l];
        const Color diffuse = path.weight * s.byType[0], glossy = path.weight * s.byType[1];
        add(classOffset(path, PathClass::DiffuseDirect), diffuse);
        add(classOffset(path, PathClass::SpecularDirect), glossy);
        add(groupOffset(int(l), layout_.lightGroups, 3), diffuse + glossy);
        if (path.depth == 0) {
            const int shadow = groupOffset(int(l), layout_.shadow, LayerLayout::kShadowFloats);
            add(shadow, diffuse + glossy);
            add(shadow < 0 ? -1 : shadow + 3, path.weight * s.unshadowed);
        }
    }
}

const std::vector<float>& LayerTally::average(int spp) {
    const float invSpp = 1.0f / float(spp);
    for (float& v : sums_) v *= invSpp;
    writeIds(spp);
    if (layout_.shadow >= 0) {
        for (size_t g = 0; g < layout_.groups; ++g) {
            float* s = &sums_[size_t(layout_.shadow) + g * LayerLayout::kShadowFloats];
            const float shadowed = Color(s[0], s[1], s[2]).luminance(), unshadowed = Color(s[3], s[4], s[5]).luminance();
            s[6] = unshadowed > 0 ? std::clamp(1.0f - shadowed / unshadowed, 0.0f, 1.0f) : 0.0f;
        }
    }
    return sums_;
}

}  // namespace penumbra
