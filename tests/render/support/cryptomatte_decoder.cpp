#include "support/cryptomatte_decoder.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>

namespace penumbra {

uint32_t specMurmur3(const std::string& key, uint32_t seed) {
    const auto* data = reinterpret_cast<const uint8_t*>(key.data());
    const int n = int(key.size());
    uint32_t h = seed;
    auto mixK = [](uint32_t k) {
        k *= 0xcc9e2d51u;
        k = (k << 15) | (k >> 17);
        return k * 0x1b873593u;
    };
    int i = 0;
    for (; i + 4 <= n; i += 4) {
        uint32_t k;
        std::memcpy(&k, data + i, 4);  // x86: little-endian, as the reference reads it
        h ^= mixK(k);
        h = (h << 13) | (h >> 19);
        h = h * 5 + 0xe6546b64u;
    }
    uint32_t k = 0;
    for (int j = n - 1; j >= i; --j) k = (k << 8) | data[j];
    if (n > i) h ^= mixK(k);
    h ^= uint32_t(n);
    h ^= h >> 16;
    h *= 0x85ebca6bu;
    h ^= h >> 13;
    h *= 0xc2b2ae35u;
    return h ^ (h >> 16);
}

float specId(const std::string& name) {
    uint32_t h = specMurmur3(name, 0);
    const uint32_t e = (h >> 23) & 0xffu;
    if (e == 0 || e == 255) h ^= 1u << 23;
    float f;
    std::memcpy(&f, &h, 4);
    return f;
}

std::string hex8(uint32_t v) {
    char s[9];
    std::snprintf(s, sizeof s, "%08x", v);
    return s;
}

float Decoded::at(int x, int y, const std::string& channel) const {
    const auto& names = spec.channelnames;
    const int c = int(std::find(names.begin(), names.end(), channel) - names.begin());
    return c < spec.nchannels ? pixels[size_t((y * spec.width + x) * spec.nchannels + c)] : NAN;
}

std::vector<std::pair<float, float>> Decoded::ranks(int x, int y) const {
    std::vector<std::pair<float, float>> out;
    for (int level = 0; level < 3; ++level) {
        const std::string prefix = layer + "0" + std::to_string(level) + ".";
        for (const char* pair : {"RG", "BA"}) {
            const float coverage = at(x, y, prefix + pair[1]);
            if (!(coverage > 0)) return out;
            out.emplace_back(at(x, y, prefix + pair[0]), coverage);
        }
    }
    return out;
}

float Decoded::matte(int x, int y, const std::string& name) const {
    const float id = specId(name);
    float coverage = 0;
    for (const auto& [rankId, rankCoverage] : ranks(x, y))
        if (rankId == id) coverage += rankCoverage;
    return coverage;
}

Decoded decodeCryptomatte(const std::string& path, const std::string& layer, int subimage) {
    Decoded d;
    d.layer = layer;
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in) << OIIO::geterror();
    if (!in) return d;
    EXPECT_TRUE(in->seek_subimage(subimage, 0));
    d.spec = in->spec();
    d.pixels.resize(size_t(d.spec.width * d.spec.height * d.spec.nchannels));
    EXPECT_TRUE(in->read_image(subimage, 0, 0, d.spec.nchannels, OIIO::TypeDesc::FLOAT, d.pixels.data()));
    const std::string prefix = "cryptomatte/" + hex8(specMurmur3(layer, 0)).substr(0, 7) + "/";
    d.name = d.spec.get_string_attribute(prefix + "name");
    d.hash = d.spec.get_string_attribute(prefix + "hash");
    d.conversion = d.spec.get_string_attribute(prefix + "conversion");
    const std::string manifest = d.spec.get_string_attribute(prefix + "manifest");
    if (!manifest.empty()) {
        const nlohmann::json entries = nlohmann::json::parse(manifest);
        for (const auto& [k, v] : entries.items()) d.manifest[k] = v.get<std::string>();
    }
    return d;
}

}  // namespace penumbra
