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

}  // namespace penumbra
