// Strict reading of the text mesh formats (Wavefront OBJ, ASCII PLY), shared by both readers.
// A token runs from its first byte to the next blank (space, tab, CR, LF) or the end of the
// text; a number must fill its token exactly. Floats are read with std::from_chars (correctly
// rounded to float, "C" locale, no leading '+'); "nan", "inf", garbage and values outside the
// float range are refused, so no malformed number is ever silently read as 0. Positions in
// messages are "line:column", both from 1, the column counted in UTF-8 characters.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

namespace penumbra {

inline bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// The end of the token that starts at `p`.
inline const char* tokenEnd(const char* p, const char* end) {
    while (p < end && !isBlank(*p)) ++p;
    return p;
}

// Why a token is not the number it should be.
enum class NumberProblem : uint8_t { None, Malformed, OutOfRange, NotFinite };

// The number (T: float, double or int64_t; an integer is an optional '-' and digits) that fills
// the token at p; on success `p` moves past it.
template <typename T>
NumberProblem readNumberToken(const char*& p, const char* end, T& value) {
    const char* stop = tokenEnd(p, end);
    const std::from_chars_result r = std::from_chars(p, stop, value);
    if (r.ec == std::errc::result_out_of_range) return NumberProblem::OutOfRange;
    if (r.ec != std::errc() || r.ptr != stop) return NumberProblem::Malformed;
    if constexpr (std::is_floating_point_v<T>)
        if (!std::isfinite(value)) return NumberProblem::NotFinite;
    p = stop;
    return NumberProblem::None;
}

// The message for a token at `token` that failed as a float (`expected a number, got "abc"`,
// `"1e39" is outside the range of a float`, `"nan" is not a finite number`) or as an integer;
// `type` names the float type in range messages.
enum class NumberKind : uint8_t { Float, Integer };
std::string numberMessage(NumberProblem problem, const char* token, const char* end, NumberKind kind = NumberKind::Float,
                          const char* type = "a float");

// The token at `token` quoted for a message ("nothing" where it is empty), cut to a readable length.
std::string quotedToken(const char* token, const char* end);

// "line:column" of the byte at `at` in `text` (counted from the start: only called on errors).
std::string textPosition(std::string_view text, const char* at);

}  // namespace penumbra
