// firstInvalidUtf8 (core/utf8.h) against a plain decoder written from RFC 3629's table of
// well-formed sequences, on random texts that mix ASCII runs (the fast path) with random bytes.
#include <gtest/gtest.h>

#include <string>

#include "core/utf8.h"
#include "math/hash.h"

namespace penumbra {
namespace {

// RFC 3629, section 4: the byte ranges of each well-formed sequence.
size_t referenceFirstInvalid(const std::string& s) {
    auto in = [](unsigned char c, int lo, int hi) { return c >= lo && c <= hi; };
    size_t i = 0;
    while (i < s.size()) {
        const auto b = [&](size_t k) { return i + k < s.size() ? static_cast<unsigned char>(s[i + k]) : 0x100; };
        const unsigned c = b(0);
        size_t length = 0;
        if (c <= 0x7F) length = 1;
        else if (in(c, 0xC2, 0xDF) && in(b(1), 0x80, 0xBF)) length = 2;
        else if (c == 0xE0 && in(b(1), 0xA0, 0xBF) && in(b(2), 0x80, 0xBF)) length = 3;
        else if ((in(c, 0xE1, 0xEC) || in(c, 0xEE, 0xEF)) && in(b(1), 0x80, 0xBF) && in(b(2), 0x80, 0xBF)) length = 3;
        else if (c == 0xED && in(b(1), 0x80, 0x9F) && in(b(2), 0x80, 0xBF)) length = 3;
        else if (c == 0xF0 && in(b(1), 0x90, 0xBF) && in(b(2), 0x80, 0xBF) && in(b(3), 0x80, 0xBF)) length = 4;
        else if (in(c, 0xF1, 0xF3) && in(b(1), 0x80, 0xBF) && in(b(2), 0x80, 0xBF) && in(b(3), 0x80, 0xBF)) length = 4;
        else if (c == 0xF4 && in(b(1), 0x80, 0x8F) && in(b(2), 0x80, 0xBF) && in(b(3), 0x80, 0xBF)) length = 4;
        else return i;
        i += length;
    }
    return std::string::npos;
}

TEST(Utf8, AgreesWithTheRfcOnRandomTexts) {
    SampleStream rng(0x0f8);
    int invalid = 0;
    for (int t = 0; t < 20000; ++t) {
        std::string s;
        const int pieces = 1 + int(rng.nextBits() % 12);
        for (int p = 0; p < pieces; ++p) {
            if (rng.next() < 0.5f) {
                s += std::string(size_t(rng.nextBits() % 20), 'a');
            } else if (rng.next() < 0.5f) {  // a well-formed character of 2 to 4 bytes
                const char* samples[] = {"\xc3\xa9", "\xe2\x82\xac", "\xf0\x9f\x98\x80", "\xed\x9f\xbf", "\xf4\x8f\xbf\xbf"};
                s += samples[rng.nextBits() % 5];
            } else {
                s += char(rng.nextBits() & 0xFF);
            }
        }
        const size_t expected = referenceFirstInvalid(s);
        invalid += expected != std::string::npos;
        ASSERT_EQ(firstInvalidUtf8(s), expected) << t;
    }
    EXPECT_GT(invalid, 1000);  // both outcomes were tried
}

}  // namespace
}  // namespace penumbra
