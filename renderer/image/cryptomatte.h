// Cryptomatte (Friedman and Jones, Psyop, 2015; specification 1.2.0): id mattes a compositor
// picks by name. Each name's id is its MurmurHash3_x86_32 (seed 0) read as a float32, with the
// exponent bit 23 flipped where the exponent would be all zeros or all ones (no denormal, inf
// or NaN ids). A pixel stores its ids ranked by coverage, two (id, coverage) pairs per float32
// RGBA layer <Type>00, <Type>01, … (R = id, G = its coverage, B = the next id, A = its
// coverage). The EXR header says, under cryptomatte/<key>/ where key is the first 7 hex digits of
// the layer name's hash: name (the layer name), hash ("MurmurHash3_32"), conversion
// ("uint32_to_float32") and manifest (a JSON object from each name to its id's bits as 8 hex
// digits).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra {

constexpr int kCryptomatteRanks = 6;  // (id, coverage) pairs per pixel: three RGBA layers

uint32_t cryptomatteIdBits(std::string_view name);
float cryptomatteId(std::string_view name);
std::string cryptomatteKey(std::string_view layerName);
std::string cryptomatteManifest(const std::vector<std::string>& names);

// One Cryptomatte layer of a file: its name ("CryptoMaterial") and the names its ids stand for.
struct CryptomatteLayer {
    std::string name;
    std::vector<std::string> names;
};

}  // namespace penumbra
