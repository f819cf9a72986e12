#include "core/json_writer.h"

#include <charconv>
#include <cmath>

namespace penumbra {

void JsonWriter::newline() {
    if (indent_ == 0) return;
    text_ += '\n';
    text_.append(nonEmpty_.size() * size_t(indent_), ' ');
}

void JsonWriter::beforeValue() {
    if (afterKey_) {
        afterKey_ = false;
        return;
    }
    if (nonEmpty_.empty()) return;
    if (nonEmpty_.back()) text_ += ',';
    nonEmpty_.back() = true;
    newline();
}

JsonWriter& JsonWriter::open(char bracket) {
    beforeValue();
    text_ += bracket;
    nonEmpty_.push_back(false);
    return *this;
}

JsonWriter& JsonWriter::close(char bracket) {
    const bool hadElements = nonEmpty_.back();
    nonEmpty_.pop_back();
    if (hadElements) newline();
    text_ += bracket;
    return *this;
}

JsonWriter& JsonWriter::key(std::string_view name) {
    beforeValue();
    quoted(name);
    text_ += indent_ > 0 ? ": " : ":";
    afterKey_ = true;
    return *this;
}

void JsonWriter::quoted(std::string_view s) {
    static const char* const kHex = "0123456789abcdef";
    text_ += '"';
    for (const char c : s) {
        const auto u = static_cast<unsigned char>(c);
        switch (c) {
            case '"': text_ += "\\\""; break;
            case '\\': text_ += "\\\\"; break;
            case '\n': text_ += "\\n"; break;
            case '\t': text_ += "\\t"; break;
            case '\r': text_ += "\\r"; break;
            default:
                if (u < 0x20) {
                    text_ += "\\u00";
                    text_ += kHex[u >> 4];
                    text_ += kHex[u & 15];
                } else {
                    text_ += c;
                }
        }
    }
    text_ += '"';
}

JsonWriter& JsonWriter::value(double v) {
    if (!std::isfinite(v)) return null();
    beforeValue();
    char buffer[32];
    text_.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
    return *this;
}

JsonWriter& JsonWriter::value(int64_t v) {
    beforeValue();
    text_ += std::to_string(v);
    return *this;
}

JsonWriter& JsonWriter::value(uint64_t v) {
    beforeValue();
    text_ += std::to_string(v);
    return *this;
}

JsonWriter& JsonWriter::value(bool v) {
    beforeValue();
    text_ += v ? "true" : "false";
    return *this;
}

JsonWriter& JsonWriter::value(std::string_view v) {
    beforeValue();
    quoted(v);
    return *this;
}

JsonWriter& JsonWriter::null() {
    beforeValue();
    text_ += "null";
    return *this;
}

}  // namespace penumbra
