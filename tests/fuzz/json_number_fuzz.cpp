// Fuzz target: the JSON number parser (scene/json_number.h, Clinger's fast path with a fallback)
// against strtod, the reference it promises to equal bit for bit. The input is taken as a
// literal when it has JSON's number grammar (what the reader hands over); anything else is
// skipped. Properties: the same double as strtod (or both beyond a double's range), and the
// exact integer for a whole number that fits.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/check.h"
#include "fuzz_target.h"
#include "scene/json_number.h"

namespace {

// -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
bool isJsonNumber(const std::string& s, bool& whole) {
    size_t i = 0;
    auto digits = [&] {
        const size_t start = i;
        while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
        return i > start;
    };
    if (i < s.size() && s[i] == '-') ++i;
    if (i < s.size() && s[i] == '0')
        ++i;
    else if (!digits())
        return false;
    whole = true;
    if (i < s.size() && s[i] == '.') {
        ++i;
        whole = false;
        if (!digits()) return false;
    }
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        whole = false;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        if (!digits()) return false;
    }
    return i == s.size();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string literal(reinterpret_cast<const char*>(data), size);
    bool whole = false;
    if (size > 4096 || !isJsonNumber(literal, whole)) return 0;
    penumbra::JsonNumber n;
    const bool finite = penumbra::parseJsonNumber(literal, n);
    errno = 0;
    const double expected = std::strtod(literal.c_str(), nullptr);
    CHECK_EQ(finite, std::isfinite(expected));
    if (finite) {
        uint64_t got, want;
        std::memcpy(&got, &n.value, sizeof got);
        std::memcpy(&want, &expected, sizeof want);
        CHECK_EQ(got, want);
    }
    if (n.isSigned) CHECK_EQ(std::to_string(n.signedValue), literal == "-0" ? "0" : literal);
    if (n.isUnsigned) CHECK_EQ(std::to_string(n.unsignedValue), literal);
    if (whole && literal.size() < 19) CHECK(n.isSigned || n.isUnsigned);
    return 0;
}
