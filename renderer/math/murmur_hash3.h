// MurmurHash3_x86_32 (Austin Appleby, public domain): the 32-bit hash Cryptomatte names its ids
// by. Bytes are read as little-endian 32-bit blocks, whatever the machine's byte order, so a
// name hashes the same everywhere.
#pragma once

#include <cstdint>
#include <string_view>

namespace penumbra {

constexpr uint32_t rotl32(uint32_t x, int r) { return (x << r) | (x >> (32 - r)); }

constexpr uint32_t murmurHash3_32(std::string_view data, uint32_t seed = 0) {
    constexpr uint32_t c1 = 0xcc9e2d51, c2 = 0x1b873593;
    const size_t blocks = data.size() / 4;
    uint32_t h = seed;
    auto byte = [&](size_t i) { return uint32_t(uint8_t(data[i])); };
    for (size_t b = 0; b < blocks; ++b) {
        uint32_t k = byte(4 * b) | byte(4 * b + 1) << 8 | byte(4 * b + 2) << 16 | byte(4 * b + 3) << 24;
        k = rotl32(k * c1, 15) * c2;
        h = rotl32(h ^ k, 13) * 5 + 0xe6546b64;
    }
    uint32_t k = 0;
    const size_t tail = 4 * blocks;
    switch (data.size() & 3) {
        case 3: k ^= byte(tail + 2) << 16; [[fallthrough]];
        case 2: k ^= byte(tail + 1) << 8; [[fallthrough]];
        case 1:
            k ^= byte(tail);
            h ^= rotl32(k * c1, 15) * c2;
    }
    h ^= uint32_t(data.size());
    h ^= h >> 16;
    h *= 0x85ebca6b;
    h ^= h >> 13;
    h *= 0xc2b2ae35;
    return h ^ (h >> 16);
}

}  // namespace penumbra
