// Path-aware access to a parsed JSON scene. JsonValue is one value with its place in the file:
// every error it raises names the file, the line and column, and the JSON-pointer key path
// (e.g. "scene.json:12:21: /objects/3/radius: …"), or the --set override it came from.
// JsonObject checks object-ness; finish(allowed) rejects any key not allowed, naming the
// allowed ones and, for a likely typo, the key meant — a typo is an error, never a silent default.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra {

struct JsonNode;
struct JsonNumber;
struct JsonTree;

class JsonValue {
  public:
    JsonValue(const JsonTree& tree, uint32_t node) : tree_(&tree), node_(node) {}

    [[noreturn]] void fail(const std::string& what) const;
    // "/objects/3/radius" ("/" for the whole file); "file:line:column" (or the file and the
    // --set override it came from): what errors start with.
    std::string path() const;
    std::string where() const;
    const std::string& file() const;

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
    // Keys of an object, in the file's order (and one at a time, without a list).
    std::vector<std::string> keys() const;
    size_t memberCount() const;
    std::string_view keyAt(size_t i) const;
    JsonValue memberAt(size_t i) const;
    std::optional<JsonValue> member(const std::string& key) const;

    // The value as compact JSON, cut to about 40 characters, for messages.
    std::string brief() const;

  private:
    const JsonNode& node() const;
    JsonNumber numberValue() const;

    const JsonTree* tree_;
    uint32_t node_;
};

class JsonObject {
  public:
    explicit JsonObject(const JsonValue& value);

    std::optional<JsonValue> optional(const std::string& key) const { return value_.member(key); }
    JsonValue required(const std::string& key) const;
    // Fails at the first key not in `allowed`, listing them, with a did-you-mean.
    void finish(const std::vector<std::string>& allowed) const;
    const JsonValue& value() const { return value_; }

  private:
    JsonValue value_;
};

// "line:column" (1-based; columns count characters) of byte `offset` of `text`.
std::string lineAndColumn(std::string_view text, size_t offset);

// " (did you mean "radius"?)" for a key one or two edits from one of `known`, else "".
std::string didYouMean(const std::string& key, const std::vector<std::string>& known);

}  // namespace penumbra
