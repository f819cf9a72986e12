// The value of a JSON number literal whose grammar has been checked (-?int(.frac)?([eE][+-]?int)?):
// the double strtod gives — correctly rounded, the same on every machine — and, for a whole
// number written without fraction or exponent that fits, the exact integer.
#pragma once

#include <cstdint>
#include <string_view>

namespace penumbra {

struct JsonNumber {
    double value = 0;
    bool isSigned = false, isUnsigned = false;  // the literal is a whole number that fits int64 / uint64
    int64_t signedValue = 0;
    uint64_t unsignedValue = 0;
};

// False when the value is beyond a double's range (it would be ±inf).
bool parseJsonNumber(std::string_view literal, JsonNumber& out);

// Clinger's fast path, which most literals take: (negative ? -1 : 1) · mantissa · 10^exponent,
// from a mantissa of `digits` decimal digits, when one rounding makes it exact — a mantissa below
// 2^53 is exact in a double, as is 10^k for k <= 22, so one multiplication or division rounds
// correctly. False, `out` untouched, otherwise (more than 19 digits: the mantissa has wrapped).
inline bool exactDecimal(uint64_t mantissa, size_t digits, int exponent, bool negative, double& out) {
    static constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                              1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    if (digits > 19 || mantissa > (uint64_t(1) << 53) || exponent < -22 || exponent > 22) return false;
    const double m = double(mantissa);
    out = exponent < 0 ? m / kPowersOfTen[-exponent] : m * kPowersOfTen[exponent];
    if (negative) out = -out;
    return true;
}

}  // namespace penumbra
