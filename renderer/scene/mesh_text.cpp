#include "scene/mesh_text.h"

#include <algorithm>

#include "core/error.h"

namespace penumbra {

std::string numberMessage(NumberProblem problem, const char* token, const char* end, NumberKind kind, const char* type) {
    const bool integer = kind == NumberKind::Integer;
    const std::string quoted = quotedToken(token, end);
    switch (problem) {
        case NumberProblem::OutOfRange: return quoted + " is outside the range of " + (integer ? "a 64-bit integer" : type);
        case NumberProblem::NotFinite: return quoted + " is not a finite number";
        default:
            return std::string(integer ? "expected an integer" : "expected a number") + ", got " + quoted;
    }
}

std::string quotedToken(const char* token, const char* end) {
    const char* stop = tokenEnd(token, end);
    return stop == token ? "nothing" : "\"" + excerpt(std::string(token, stop), 40) + "\"";
}

std::string textPosition(std::string_view text, const char* at) {
    const char* begin = text.data();
    const size_t line = 1 + size_t(std::count(begin, at, '\n'));
    const char* lineStart = at;
    while (lineStart > begin && lineStart[-1] != '\n') --lineStart;
    // A column counts characters: every byte but UTF-8 continuation bytes.
    const size_t column = 1 + size_t(std::count_if(lineStart, at, [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
    return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace penumbra
