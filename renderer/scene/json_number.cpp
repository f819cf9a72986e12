#include "scene/json_number.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

namespace penumbra {

// Most literals take Clinger's fast path: a mantissa of at most 15 significant digits is exact
// in a double, as is 10^k for k <= 22, so one multiplication or division rounds correctly. The
// rest go to std::from_chars, correctly rounded as well, and strtod where that is out of range
// (to tell an overflow, refused, from an underflow to 0 or a denormal, kept).
bool parseJsonNumber(std::string_view literal, JsonNumber& out) {
    static constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                              1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const char* p = literal.data();
    const char* end = p + literal.size();
    const bool negative = p != end && *p == '-';
    if (negative) ++p;
    uint64_t mantissa = 0;
    int digits = 0;    // significant digits in the mantissa; 16 and more: not the fast path
    int exponent = 0;  // of ten, applied to the mantissa
    bool integral = true;
    auto digit = [&](char c, bool fraction) {
        if (digits < 18) {
            mantissa = mantissa * 10 + uint64_t(c - '0');
            digits += mantissa != 0;
            exponent -= fraction;
        } else {
            digits = 19;
            exponent += !fraction;
        }
    };
    for (; p != end && *p >= '0' && *p <= '9'; ++p) digit(*p, false);
    if (p != end && *p == '.') {
        integral = false;
        for (++p; p != end && *p >= '0' && *p <= '9'; ++p) digit(*p, true);
    }
    if (p != end) {  // [eE][+-]?digits
        integral = false;
        ++p;
        const bool negativeExponent = p != end && *p == '-';
        if (p != end && (*p == '-' || *p == '+')) ++p;
        int e = 0;
        for (; p != end; ++p) e = e < 100000 ? e * 10 + (*p - '0') : e;
        exponent += negativeExponent ? -e : e;
    }
    const char* begin = literal.data();
    if (digits <= 15 && exponent >= -22 && exponent <= 22) {
        const double m = double(mantissa);
        out.value = exponent < 0 ? m / kPowersOfTen[-exponent] : m * kPowersOfTen[exponent];
        if (negative) out.value = -out.value;
    } else if (std::from_chars(begin, end, out.value).ec != std::errc()) {
        out.value = std::strtod(std::string(literal).c_str(), nullptr);
        if (!std::isfinite(out.value)) return false;
    }
    out.isSigned = out.isUnsigned = false;
    if (!integral) return true;
    if (negative)
        out.isSigned = std::from_chars(begin, end, out.signedValue).ec == std::errc();
    else
        out.isUnsigned = std::from_chars(begin, end, out.unsignedValue).ec == std::errc();
    return true;
}

}  // namespace penumbra
