// Typed, path-aware access to a parsed JSON scene (nlohmann_json stays inside scene/).
// JsonValue pairs a value with its JSON-pointer key path (e.g. "/objects/3/radius") so every
// error names the file and the exact key. JsonObject additionally records which keys the
// parser asked for; finish() rejects any other key, so a typo is an error, never a silent
// default.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "math/color.h"
#include "math/vec3.h"

namespace penumbra {

class JsonValue {
  public:
    JsonValue(const nlohmann::json& json, std::string path, const std::string& file)
        : json_(&json), path_(std::move(path)), file_(&file) {}

    [[noreturn]] void fail(const std::string& what) const;
    const std::string& path() const { return path_; }
    const std::string& file() const { return *file_; }
    const nlohmann::json& raw() const { return *json_; }

    bool isString() const { return json_->is_string(); }
    bool isNumber() const { return json_->is_number(); }
    bool isArray() const { return json_->is_array(); }
    bool isObject() const { return json_->is_object(); }
    bool isNull() const { return json_->is_null(); }

    double number() const;          // any finite number
    double positiveNumber() const;  // > 0
    double nonNegativeNumber() const;
    long long integer(long long minValue, long long maxValue) const;
    uint64_t unsignedInteger() const;
    bool boolean() const;
    std::string string() const;
    // One of `allowed`, else an error listing them.
    std::string choice(const std::vector<std::string>& allowed) const;
    Vec3 vec3() const;  // [x, y, z], finite
    // [r, g, b] or a single number for grey; finite and >= 0, and <= maxValue per channel.
    Color color(float maxValue = INFINITY) const;
    std::vector<double> numbers(size_t count) const;  // an array of exactly `count` numbers
    size_t size() const;                              // array length (fails if not an array)
    JsonValue at(size_t index) const;

  private:
    const nlohmann::json* json_;
    std::string path_;
    const std::string* file_;
};

class JsonObject {
  public:
    explicit JsonObject(const JsonValue& value);

    std::optional<JsonValue> optional(const std::string& key);
    JsonValue required(const std::string& key);
    // Fails naming each unknown key and the keys this object allows.
    void finish() const;
    const JsonValue& value() const { return value_; }

  private:
    JsonValue value_;
    std::vector<std::string> known_;
};

}  // namespace penumbra
