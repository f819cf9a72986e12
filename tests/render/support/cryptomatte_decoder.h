// A Cryptomatte reader written from the specification (1.2.0), sharing no code with the writer
// (image/cryptomatte.h): MurmurHash3_x86_32, the uint32_to_float32 conversion, a file's layer
// read back through OpenImageIO with its cryptomatte/<key>/ header entries, and the matte of a
// name as the specification computes it (the sum of the coverages of the ranks holding its id).
#pragma once

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace penumbra {

uint32_t specMurmur3(const std::string& key, uint32_t seed);
// "uint32_to_float32": the hash's bits as a float, bit 23 flipped where the exponent would be 0 or 255.
float specId(const std::string& name);
std::string hex8(uint32_t v);

// One Cryptomatte layer of an EXR part, with every channel of that part.
struct Decoded {
    std::string layer;  // "CryptoMaterial", "CryptoObject"
    OIIO::ImageSpec spec;
    std::vector<float> pixels;
    std::map<std::string, std::string> manifest;
    std::string name, hash, conversion;

    // Channel `channel` of pixel (x, y); NaN when the part has no such channel.
    float at(int x, int y, const std::string& channel) const;
    // The specification's matte: Σ coverage over the ranks whose id is the name's.
    float matte(int x, int y, const std::string& name) const;
    // The (id, coverage) pairs of pixel (x, y) in rank order, up to the first zero coverage.
    std::vector<std::pair<float, float>> ranks(int x, int y) const;
};

// Reads `layer` of subimage `subimage` of `path`; test failures (not exceptions) when it cannot.
Decoded decodeCryptomatte(const std::string& path, const std::string& layer, int subimage = 0);

}  // namespace penumbra
