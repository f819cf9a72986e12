#include "image/cryptomatte.h"

#include <cstdio>
#include <cstring>

#include "core/json_writer.h"
#include "math/murmur_hash3.h"

namespace penumbra {

namespace {

std::string hex8(uint32_t bits) {
    char text[9];
    std::snprintf(text, sizeof text, "%08x", bits);
    return text;
}

}  // namespace

uint32_t cryptomatteIdBits(std::string_view name) {
    uint32_t bits = murmurHash3_32(name);
    const uint32_t exponent = (bits >> 23) & 0xff;
    if (exponent == 0 || exponent == 0xff) bits ^= 1u << 23;
    return bits;
}

float cryptomatteId(std::string_view name) {
    const uint32_t bits = cryptomatteIdBits(name);
    float id;
    std::memcpy(&id, &bits, sizeof id);
    return id;
}

std::string cryptomatteKey(std::string_view layerName) { return hex8(murmurHash3_32(layerName)).substr(0, 7); }

std::string cryptomatteManifest(const std::vector<std::string>& names) {
    JsonWriter json(0);
    json.beginObject();
    for (const std::string& name : names) json.key(name).value(hex8(cryptomatteIdBits(name)));
    json.endObject();
    return json.text();
}

}  // namespace penumbra
