// Counter-based random numbers: every value is a pure function of its key, so an image
// does not depend on thread count, tile order or crop window. The key of a sample is
// (pixel x, pixel y, sample index, dimension, scene seed); `mix64` is the SplitMix64 /
// Stafford variant-13 finaliser, a bijection on 64 bits with full avalanche.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

namespace penumbra {

constexpr uint64_t mix64(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

// Folds several words into one well-mixed 64-bit key (order matters).
constexpr uint64_t hashWords(uint64_t a, uint64_t b) { return mix64(a ^ mix64(b + 0x9e3779b97f4a7c15ull)); }
constexpr uint64_t hashWords(uint64_t a, uint64_t b, uint64_t c) { return hashWords(hashWords(a, b), c); }
constexpr uint64_t hashWords(uint64_t a, uint64_t b, uint64_t c, uint64_t d) { return hashWords(hashWords(a, b, c), d); }

// A 64-bit digest of `size` bytes: for fingerprints and checksums, not for random numbers. 32
// bytes at a time in four lanes, which the processor overlaps (one chain of hashWords was
// latency-bound: a tenth of a 167 MB scene's load), each word folded in by an odd multiply and
// an xorshift — both bijections, so a lane's state changes whenever one of its words does; then
// the lanes, the words left, the tail and the length through hashWords.
inline uint64_t hashBytes(const void* data, size_t size, uint64_t seed = 0) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    auto word = [p](size_t i) {  // little-endian on every machine, so a digest is the same everywhere
        uint64_t w;
        std::memcpy(&w, p + i, 8);
        if constexpr (__BYTE_ORDER__ == __ORDER_BIG_ENDIAN__) w = __builtin_bswap64(w);
        return w;
    };
    uint64_t h = seed;
    size_t i = 0;
    if (size >= 32) {
        uint64_t lanes[4] = {seed, seed + 1, seed + 2, seed + 3};
        for (; i + 32 <= size; i += 32)
            for (size_t k = 0; k < 4; ++k) {
                const uint64_t x = (lanes[k] ^ word(i + 8 * k)) * 0xbf58476d1ce4e5b9ull;
                lanes[k] = x ^ (x >> 31);
            }
        h = hashWords(hashWords(lanes[0], lanes[1]), hashWords(lanes[2], lanes[3]));
    }
    for (; i + 8 <= size; i += 8) h = hashWords(h, word(i));
    uint64_t tail = 0;
    for (int b = 0; i < size; ++i, ++b) tail |= uint64_t(p[i]) << (8 * b);
    return hashWords(h, tail, uint64_t(size));
}
inline uint64_t hashBytes(std::string_view bytes, uint64_t seed = 0) { return hashBytes(bytes.data(), bytes.size(), seed); }

// A uniform float in [0, 1) from the top 24 bits (exactly representable, never 1).
constexpr float toUnitFloat(uint64_t bits) { return float(bits >> 40) * 0x1p-24f; }

// Random stream of one pixel sample: draws are keyed by (stream key, dimension).
// Holds no state beyond a counter, so it costs nothing to create per sample.
class SampleStream {
  public:
    constexpr SampleStream(uint64_t key) : key_(key) {}
    constexpr float next() { return toUnitFloat(mix64(key_ + 0x9e3779b97f4a7c15ull * ++dimension_)); }
    constexpr uint64_t nextBits() { return mix64(key_ ^ mix64(++dimension_ * 0xd1b54a32d192ed03ull)); }
    // Passes over the next n numbers (as n calls of next() or nextBits() would) without drawing them.
    constexpr void skip(uint64_t n) { dimension_ += n; }
    constexpr uint64_t key() const { return key_; }

  private:
    uint64_t key_;
    uint64_t dimension_ = 0;
};

}  // namespace penumbra
