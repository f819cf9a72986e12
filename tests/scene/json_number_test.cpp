// JSON number literals become exactly the doubles strtod gives (scene/json_number.h): a fast path
// that rounds once must agree bit for bit with the correctly rounded conversion, on random
// literals of every shape (1 to 25 digits, fractions, exponents to ±350, leading zeros, signs)
// and on the cases that trip conversions up; whole numbers also give their exact integer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "math/hash.h"
#include "scene/json_number.h"

namespace penumbra {
namespace {

uint64_t bits(double d) {
    uint64_t b;
    std::memcpy(&b, &d, sizeof b);
    return b;
}

void expectStrtod(const std::string& literal) {
    JsonNumber n;
    const double expected = std::strtod(literal.c_str(), nullptr);
    ASSERT_EQ(parseJsonNumber(literal, n), std::isfinite(expected)) << literal;
    if (std::isfinite(expected)) ASSERT_EQ(bits(n.value), bits(expected)) << literal << " gave " << n.value;
}

TEST(JsonNumber, AgreesWithStrtodOnRandomLiterals) {
    SampleStream rng(0x5e7);
    auto digits = [&](int count, bool leadingNonZero) {
        std::string s;
        for (int i = 0; i < count; ++i) s += char('0' + (i == 0 && leadingNonZero ? 1 + rng.nextBits() % 9 : rng.nextBits() % 10));
        return s;
    };
    for (int i = 0; i < 300000; ++i) {
        std::string literal = rng.next() < 0.3f ? "-" : "";
        const int intDigits = int(rng.nextBits() % 12);
        literal += intDigits == 0 ? "0" : digits(intDigits, true);
        if (rng.next() < 0.7f) literal += "." + digits(1 + int(rng.nextBits() % 22), false);
        if (rng.next() < 0.4f)
            literal += std::string(rng.next() < 0.5f ? "e" : "E") + (rng.next() < 0.5f ? "-" : "") +
                       std::to_string(rng.nextBits() % (rng.next() < 0.9f ? 40 : 350));
        expectStrtod(literal);
    }
}

TEST(JsonNumber, AgreesWithStrtodOnHardCases) {
    for (const char* literal :
         {"0", "-0", "0.0", "1", "9007199254740992", "9007199254740993", "9007199254740994", "123456789012345",
          "1234567890123456", "0.1", "0.2", "0.3", "2.2250738585072011e-308", "2.2250738585072012e-308",
          "4.9406564584124654e-324", "2.4703282292062327e-324", "1.7976931348623157e308", "1.7976931348623158e308",
          "1e308", "1e309", "1e-400", "8.98846567431158e307", "1e22", "1e23", "123456789e-22", "123456789e-23",
          "3.4028234663852886e38", "1.00000000000000011102230246251565404236316680908203125",
          "1.000000000000000111022302462515654042363166809082031250001", "0.000000000000000000000000000000000001",
          "100000000000000000000000000000000000001", "7.0064923216240854e-46", "1.4e-45"})
        expectStrtod(literal);
}

TEST(JsonNumber, WholeNumbersGiveTheirExactInteger) {
    JsonNumber n;
    ASSERT_TRUE(parseJsonNumber("18446744073709551615", n));
    EXPECT_TRUE(n.isUnsigned);
    EXPECT_EQ(n.unsignedValue, 18446744073709551615ull);
    ASSERT_TRUE(parseJsonNumber("-9223372036854775808", n));
    EXPECT_TRUE(n.isSigned);
    EXPECT_EQ(n.signedValue, INT64_MIN);
    ASSERT_TRUE(parseJsonNumber("18446744073709551616", n));  // one past uint64: a double only
    EXPECT_FALSE(n.isUnsigned);
    EXPECT_EQ(n.value, 18446744073709551616.0);
    ASSERT_TRUE(parseJsonNumber("4.0", n));  // written with a fraction: not an integer literal
    EXPECT_FALSE(n.isUnsigned || n.isSigned);
}

}  // namespace
}  // namespace penumbra
