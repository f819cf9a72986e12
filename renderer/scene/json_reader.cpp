#include "scene/json_reader.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace penumbra {

namespace {

std::string describe(const nlohmann::json& j) {
    std::string text = j.dump();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return text;
}

std::string joinQuoted(const std::vector<std::string>& items) {
    std::string out;
    for (size_t i = 0; i < items.size(); ++i) out += (i ? ", \"" : "\"") + items[i] + "\"";
    return out;
}

}  // namespace

void JsonValue::fail(const std::string& what) const { throw SceneError(*file_ + ": " + (path_.empty() ? "/" : path_), what); }

double JsonValue::number() const {
    if (!json_->is_number()) fail("expected a number, got " + describe(*json_));
    const double v = json_->get<double>();
    if (!std::isfinite(v)) fail("expected a finite number, got " + describe(*json_));
    return v;
}

double JsonValue::positiveNumber() const {
    const double v = number();
    if (!(v > 0)) fail("expected a positive number, got " + describe(*json_));
    return v;
}

double JsonValue::nonNegativeNumber() const {
    const double v = number();
    if (v < 0) fail("expected a number >= 0, got " + describe(*json_));
    return v;
}

long long JsonValue::integer(long long minValue, long long maxValue) const {
    const double v = number();
    if (v != std::floor(v) || v < double(minValue) || v > double(maxValue))
        fail("expected a whole number from " + std::to_string(minValue) + " to " + std::to_string(maxValue) +
             ", got " + describe(*json_));
    return (long long)v;
}

uint64_t JsonValue::unsignedInteger() const {
    if (json_->is_number_unsigned()) return json_->get<uint64_t>();
    if (json_->is_number_integer() && json_->get<long long>() >= 0) return uint64_t(json_->get<long long>());
    fail("expected a whole number >= 0, got " + describe(*json_));
}

bool JsonValue::boolean() const {
    if (!json_->is_boolean()) fail("expected true or false, got " + describe(*json_));
    return json_->get<bool>();
}

std::string JsonValue::string() const {
    if (!json_->is_string()) fail("expected a string, got " + describe(*json_));
    return json_->get<std::string>();
}

std::string JsonValue::choice(const std::vector<std::string>& allowed) const {
    const std::string s = string();
    for (const std::string& a : allowed)
        if (a == s) return s;
    fail("unknown value \"" + s + "\"; allowed: " + joinQuoted(allowed));
}

std::vector<double> JsonValue::numbers(size_t count) const {
    if (!json_->is_array() || json_->size() != count)
        fail("expected an array of " + std::to_string(count) + " numbers, got " + describe(*json_));
    std::vector<double> out;
    for (size_t i = 0; i < count; ++i) out.push_back(at(i).number());
    return out;
}

Vec3 JsonValue::vec3() const {
    const std::vector<double> v = numbers(3);
    return {float(v[0]), float(v[1]), float(v[2])};
}

Color JsonValue::color(float maxValue) const {
    Color c;
    if (json_->is_number()) {
        c = Color(float(number()));
    } else {
        const std::vector<double> v = numbers(3);
        c = {float(v[0]), float(v[1]), float(v[2])};
    }
    for (int k = 0; k < 3; ++k) {
        if (c[k] < 0) fail("colour channels must be >= 0, got " + describe(*json_));
        if (c[k] > maxValue)
            fail("colour channels must be <= " + std::to_string(maxValue).substr(0, 3) + " here, got " + describe(*json_));
    }
    return c;
}

size_t JsonValue::size() const {
    if (!json_->is_array()) fail("expected an array, got " + describe(*json_));
    return json_->size();
}

JsonValue JsonValue::at(size_t index) const { return {(*json_)[index], path_ + "/" + std::to_string(index), *file_}; }

JsonObject::JsonObject(const JsonValue& value) : value_(value) {
    if (!value.isObject()) value.fail("expected an object {...}, got " + describe(value.raw()));
}

std::optional<JsonValue> JsonObject::optional(const std::string& key) {
    known_.push_back(key);
    const auto it = value_.raw().find(key);
    if (it == value_.raw().end()) return std::nullopt;
    return JsonValue(*it, value_.path() + "/" + key, value_.file());
}

JsonValue JsonObject::required(const std::string& key) {
    std::optional<JsonValue> v = optional(key);
    if (!v) value_.fail("missing required key \"" + key + "\"");
    return *v;
}

void JsonObject::finish() const {
    for (auto it = value_.raw().begin(); it != value_.raw().end(); ++it) {
        bool found = false;
        for (const std::string& k : known_) found = found || k == it.key();
        if (!found)
            JsonValue(*it, value_.path() + "/" + it.key(), value_.file())
                .fail("unknown key \"" + it.key() + "\"; allowed here: " + joinQuoted(known_));
    }
}

}  // namespace penumbra
