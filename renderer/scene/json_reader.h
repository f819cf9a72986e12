// Path-aware access to a parsed JSON scene; the JSON library itself stays inside
// json_reader.cpp. JsonValue pairs a value with its JSON-pointer key path (e.g.
// "/objects/3/radius") and its file, so every error names the file and the exact key.
// JsonObject checks object-ness and records which keys were looked at; finish(allowed) rejects
// any other key, naming the allowed ones and, for a likely typo, the key meant — a typo is an
// error, never a silent default.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace penumbra {

class JsonDocument;

class JsonValue {
  public:
    [[noreturn]] void fail(const std::string& what) const;
    const std::string& path() const { return path_; }
    const std::string& file() const { return *file_; }

    bool isString() const;
    bool isNumber() const;
    bool isBoolean() const;
    bool isArray() const;
    bool isObject() const;
    bool isNull() const;

    // Each fails, naming what was expected, when the value is not of that kind.
    double number() const;  // any finite number
    bool boolean() const;
    std::string string() const;
    size_t size() const;  // array length
    JsonValue at(size_t index) const;
    // A whole number written as one (no fraction or exponent) that fits; false otherwise.
    bool integer(long long& out) const;
    bool unsignedInteger(uint64_t& out) const;
    // Keys of an object, in the file's order.
    std::vector<std::string> keys() const;
    std::optional<JsonValue> member(const std::string& key) const;

    // The value as compact JSON, cut to about 40 characters, for messages.
    std::string brief() const;

    // An empty object standing for a section the file leaves out, at `path`.
    static JsonValue emptyObject(std::string path, const std::string& file);

  private:
    friend class JsonDocument;
    JsonValue(const void* node, std::string path, const std::string& file)
        : node_(node), path_(std::move(path)), file_(&file) {}

    const void* node_;  // the library's node, owned by the document
    std::string path_;
    const std::string* file_;
};

class JsonObject {
  public:
    explicit JsonObject(const JsonValue& value);

    std::optional<JsonValue> optional(const std::string& key);
    JsonValue required(const std::string& key);
    // Fails at the first key not in `allowed`, listing them, with a did-you-mean.
    void finish(const std::vector<std::string>& allowed) const;
    const JsonValue& value() const { return value_; }

  private:
    JsonValue value_;
};

// " (did you mean "radius"?)" for a key one or two edits from one of `known`, else "".
std::string didYouMean(const std::string& key, const std::vector<std::string>& known);

}  // namespace penumbra
