// JsonWriter: writes JSON text (RFC 8259) for the files Penumbra produces (--stats, traces,
// benchmark results), so no module but scene/ needs a JSON library. Pretty-printed with
// `indent` spaces per level (0: one line). Numbers as the shortest text that reads back exactly;
// a non-finite number becomes null (JSON has none). Strings are UTF-8; quotes, backslashes and
// control characters are escaped. The caller keeps keys and values alternating inside objects.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra {

class JsonWriter {
  public:
    explicit JsonWriter(int indent = 2) : indent_(indent) {}

    JsonWriter& beginObject() { return open('{'); }
    JsonWriter& endObject() { return close('}'); }
    JsonWriter& beginArray() { return open('['); }
    JsonWriter& endArray() { return close(']'); }
    JsonWriter& key(std::string_view name);

    JsonWriter& value(double v);
    JsonWriter& value(int v) { return value(int64_t(v)); }
    JsonWriter& value(int64_t v);
    JsonWriter& value(uint64_t v);
    JsonWriter& value(bool v);
    JsonWriter& value(std::string_view v);
    JsonWriter& value(const char* v) { return value(std::string_view(v)); }
    JsonWriter& null();

    const std::string& text() const { return text_; }

  private:
    JsonWriter& open(char bracket);
    JsonWriter& close(char bracket);
    void beforeValue();
    void newline();
    void quoted(std::string_view s);

    int indent_;
    std::string text_;
    std::vector<bool> nonEmpty_;  // per open container: has it an element yet
    bool afterKey_ = false;
};

}  // namespace penumbra
