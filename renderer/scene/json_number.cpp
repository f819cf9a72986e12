#include "scene/json_number.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

namespace penumbra {

namespace {

// The four ASCII digits at `p` as a number, four at a time (the loads are little-endian): false
// when one of them is not a digit. A byte is '0'…'9' iff adding 0x46 and subtracting 0x30 both
// leave its high bit clear (fast_float's test); then (v·10 + v>>8) pairs the digits in bytes 0 and 2.
bool fourDigits(const char* p, uint32_t& value) {
    uint32_t v;
    std::memcpy(&v, p, 4);
    if (((v + 0x46464646u) | (v - 0x30303030u)) & 0x80808080u) return false;
    v -= 0x30303030u;
    v = v * 10 + (v >> 8);
    value = (v & 0xFF) * 100 + ((v >> 16) & 0xFF);
    return true;
}

// Appends the digits from `p` on to `mantissa` (modulo 2^64: the caller counts the digits) and
// returns where they end; four at a time where four lie before `end` (the literal's own bytes).
const char* appendDigits(const char* p, const char* end, uint64_t& mantissa) {
    if constexpr (__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__) {
        uint32_t four;
        for (; end - p >= 4 && fourDigits(p, four); p += 4) mantissa = mantissa * 10000 + four;
    }
    for (unsigned d; p != end && (d = unsigned(*p - '0')) < 10; ++p) mantissa = mantissa * 10 + d;
    return p;
}

}  // namespace

// Most literals take Clinger's fast path (exactDecimal). The rest go to std::from_chars,
// correctly rounded as well, and strtod where that is out of range (to tell an overflow,
// refused, from an underflow to 0 or a denormal, kept).
bool parseJsonNumber(std::string_view literal, JsonNumber& out) {
    const char* const begin = literal.data();
    const char* const end = begin + literal.size();
    const char* p = begin;
    const bool negative = p != end && *p == '-';
    p += negative;
    // Every digit, integer and fraction, into one mantissa: exact while there are at most 19
    // (10^19 < 2^64); more, and it has wrapped, which the count says.
    uint64_t mantissa = 0;
    const char* const digitsBegin = p;
    p = appendDigits(p, end, mantissa);
    size_t digits = size_t(p - digitsBegin);
    int exponent = 0;  // of ten, applied to the mantissa
    bool integral = true;
    if (p != end && *p == '.') {
        integral = false;
        const char* const fraction = ++p;
        p = appendDigits(p, end, mantissa);
        digits += size_t(p - fraction);
        exponent = -int(p - fraction);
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
    if (!exactDecimal(mantissa, digits, exponent, negative, out.value) &&
        std::from_chars(begin, end, out.value).ec != std::errc()) {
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
