#include "image/film.h"

#include <algorithm>

#include "core/check.h"
#include "image/aov.h"

namespace penumbra {

Film::Film(int fullWidth, int fullHeight, const PixelBounds& dataWindow, AovSet aovs,
           std::vector<std::string> lightGroups)
    : fullWidth_(fullWidth), fullHeight_(fullHeight), window_(dataWindow), aovs_(aovs),
      lightGroups_(std::move(lightGroups)) {
    const size_t n = size_t(window_.width()) * size_t(window_.height());
    rgb_.resize(n);
    alpha_.resize(n);
    if (hasAov(aovs, Aov::Depth)) depth_.resize(n);
    if (hasAov(aovs, Aov::Normal)) normal_.resize(n);
    if (hasAov(aovs, Aov::Albedo)) albedo_.resize(n);
    if (hasAov(aovs, Aov::Samples)) samples_.resize(n);
    if (hasAov(aovs, Aov::Spp)) spp_.resize(n);
    if (hasAov(aovs, Aov::Error)) error_.resize(n);
    if (hasAov(aovs, Aov::Cost)) cost_.resize(n);
    for (const AovInfo& a : aovTable())
        if (a.layer && hasAov(aovs, a.aov))
            layerFloats_ += a.channels.size() * (a.perLightGroup ? lightGroups_.size() : 1);
    layers_.resize(n * layerFloats_);
}

size_t Film::bytesPerPixel(AovSet aovs, size_t lightGroups) {
    size_t bytes = sizeof(Color) + sizeof(float);  // rgb_, alpha_
    if (hasAov(aovs, Aov::Depth)) bytes += sizeof(float);
    if (hasAov(aovs, Aov::Normal)) bytes += sizeof(Vec3);
    if (hasAov(aovs, Aov::Albedo)) bytes += sizeof(Color);
    if (hasAov(aovs, Aov::Samples)) bytes += sizeof(float);
    if (hasAov(aovs, Aov::Spp)) bytes += sizeof(float);
    if (hasAov(aovs, Aov::Error)) bytes += sizeof(float);
    for (const AovInfo& a : aovTable())
        if (a.layer && hasAov(aovs, a.aov)) bytes += sizeof(float) * a.channels.size() * (a.perLightGroup ? lightGroups : 1);
    return bytes;
}

int Film::layerOffset(Aov aov, int group) const {
    size_t offset = 0;
    for (const AovInfo& a : aovTable()) {
        if (!a.layer || !hasAov(aovs_, a.aov)) continue;
        if (a.aov == aov) return int(offset + size_t(group) * a.channels.size());
        offset += a.channels.size() * (a.perLightGroup ? lightGroups_.size() : 1);
    }
    return -1;
}

void Film::setLayers(int x, int y, const float* values) {
    std::copy(values, values + layerFloats_, layers_.begin() + std::ptrdiff_t(index(x, y) * layerFloats_));
}

FilmChannels Film::channels(Aov aov, int group) const {
    // Color and Vec3 are plain float triples, so their buffers are read as strided floats.
    static_assert(sizeof(Color) == 3 * sizeof(float) && sizeof(Vec3) == 3 * sizeof(float));
    switch (aov) {
        case Aov::Depth: return {depth_.data(), 1};
        case Aov::Normal: return {&normal_.data()->x, 3};
        case Aov::Albedo: return {&albedo_.data()->r, 3};
        case Aov::Samples: return {samples_.data(), 1};
        case Aov::Spp: return {spp_.data(), 1};
        case Aov::Error: return {error_.data(), 1};
        case Aov::Cost: return {cost_.data(), 1};
        default: break;
    }
    const int offset = layerOffset(aov, group);
    if (offset >= 0) return {layers_.data() + offset, layerFloats_};
    return {nullptr, 0};
}

void Film::set(int x, int y, const FilmPixel& px) {
    DCHECK(x >= window_.x0 && x < window_.x1 && y >= window_.y0 && y < window_.y1);
    const size_t i = index(x, y);
    rgb_[i] = px.rgb;
    alpha_[i] = px.alpha;
    if (!depth_.empty()) depth_[i] = px.depth;
    if (!normal_.empty()) normal_[i] = px.normal;
    if (!albedo_.empty()) albedo_[i] = px.albedo;
    if (!samples_.empty()) samples_[i] = px.samples;
    if (!spp_.empty()) spp_[i] = px.spp;
    if (!error_.empty()) error_[i] = px.error;
    if (!cost_.empty()) cost_[i] = px.cost;
}

FilmPixel Film::pixel(int x, int y) const {
    DCHECK(x >= window_.x0 && x < window_.x1 && y >= window_.y0 && y < window_.y1);
    const size_t i = index(x, y);
    FilmPixel px;
    px.rgb = rgb_[i];
    px.alpha = alpha_[i];
    if (!depth_.empty()) px.depth = depth_[i];
    if (!normal_.empty()) px.normal = normal_[i];
    if (!albedo_.empty()) px.albedo = albedo_[i];
    if (!samples_.empty()) px.samples = samples_[i];
    if (!spp_.empty()) px.spp = spp_[i];
    if (!error_.empty()) px.error = error_[i];
    if (!cost_.empty()) px.cost = cost_[i];
    return px;
}

}  // namespace penumbra
