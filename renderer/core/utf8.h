// UTF-8 validity of a whole text, fast where it is ASCII (eight bytes at a time): the offset of
// the first byte that does not begin or continue a well-formed UTF-8 sequence (overlong forms,
// surrogates and code points past U+10FFFF are ill-formed, RFC 3629), or npos.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

namespace penumbra {

inline size_t firstInvalidUtf8(std::string_view text) {
    const auto* s = reinterpret_cast<const unsigned char*>(text.data());
    const size_t n = text.size();
    size_t i = 0;
    while (i < n) {
        if (i + 8 <= n) {
            uint64_t word;
            std::memcpy(&word, s + i, 8);
            if ((word & 0x8080808080808080ull) == 0) {
                i += 8;
                continue;
            }
        }
        const unsigned char c = s[i];
        if (c < 0x80) {
            ++i;
            continue;
        }
        size_t length;
        unsigned char lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
        if (c >= 0xC2 && c <= 0xDF) {
            length = 2;
        } else if (c >= 0xE0 && c <= 0xEF) {
            length = 3;
            if (c == 0xE0) lo = 0xA0;  // not overlong
            if (c == 0xED) hi = 0x9F;  // not a surrogate
        } else if (c >= 0xF0 && c <= 0xF4) {
            length = 4;
            if (c == 0xF0) lo = 0x90;  // not overlong
            if (c == 0xF4) hi = 0x8F;  // not past U+10FFFF
        } else {
            return i;
        }
        if (i + length > n || s[i + 1] < lo || s[i + 1] > hi) return i;
        for (size_t k = 2; k < length; ++k)
            if (s[i + k] < 0x80 || s[i + k] > 0xBF) return i;
        i += length;
    }
    return std::string_view::npos;
}

}  // namespace penumbra
