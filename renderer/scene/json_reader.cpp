// JsonValue, JsonObject and JsonDocument on nlohmann_json, the one file that includes it.
#include "scene/json_reader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "scene/json_document.h"

namespace penumbra {

namespace {

using nlohmann::json;

const json& node(const void* p) { return *static_cast<const json*>(p); }

std::string joinQuoted(const std::vector<std::string>& items) {
    std::string out;
    for (size_t i = 0; i < items.size(); ++i) out += (i ? ", \"" : "\"") + items[i] + "\"";
    return out;
}

// Optimal string alignment distance (Levenshtein with transpositions), capped: at most `limit`+1.
size_t editDistance(const std::string& a, const std::string& b, size_t limit) {
    if (a.size() > b.size() + limit || b.size() > a.size() + limit) return limit + 1;
    std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
    for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (size_t i = 1; i <= a.size(); ++i)
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}

// "file:line:column: message" for a JSON syntax error at byte offset `byte` (1-based, as
// nlohmann reports the position after the offending character).
[[noreturn]] void throwSyntaxError(const std::string& text, const std::string& file, size_t byte, const std::string& what) {
    size_t line = 1, column = 1;
    for (size_t i = 0; i + 1 < byte && i < text.size(); ++i) {  // byte 0: unknown, report 1:1
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    // nlohmann's message reads "[json.exception.parse_error.101] parse error at line L, column C: detail".
    std::string detail = what;
    const size_t colon = detail.find(": ");
    if (colon != std::string::npos) detail = detail.substr(colon + 2);
    throw SceneError(file + ":" + std::to_string(line) + ":" + std::to_string(column), detail);
}

}  // namespace

std::string didYouMean(const std::string& key, const std::vector<std::string>& known) {
    const size_t limit = key.size() <= 3 ? 1 : 2;
    size_t best = limit + 1;
    std::string meant;
    for (const std::string& k : known) {
        const size_t d = editDistance(key, k, limit);
        if (d < best) {
            best = d;
            meant = k;
        }
    }
    return meant.empty() ? "" : " (did you mean \"" + meant + "\"?)";
}

void JsonValue::fail(const std::string& what) const {
    throw SceneError(excerpt(*file_, 200) + ": " + (path_.empty() ? "/" : excerpt(path_, 120)), what);
}

bool JsonValue::isString() const { return node(node_).is_string(); }
bool JsonValue::isNumber() const { return node(node_).is_number(); }
bool JsonValue::isBoolean() const { return node(node_).is_boolean(); }
bool JsonValue::isArray() const { return node(node_).is_array(); }
bool JsonValue::isObject() const { return node(node_).is_object(); }
bool JsonValue::isNull() const { return node(node_).is_null(); }

JsonValue JsonValue::emptyObject(std::string path, const std::string& file) {
    static const json kEmpty = json::object();
    return {&kEmpty, std::move(path), file};
}

std::string JsonValue::brief() const {
    std::string text = node(node_).dump();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return text;
}

double JsonValue::number() const {
    if (!isNumber()) fail("expected a number, got " + brief());
    const double v = node(node_).get<double>();
    if (!std::isfinite(v)) fail("expected a finite number, got " + brief());
    return v;
}

bool JsonValue::boolean() const {
    if (!isBoolean()) fail("expected true or false, got " + brief());
    return node(node_).get<bool>();
}

std::string JsonValue::string() const {
    if (!isString()) fail("expected a string, got " + brief());
    return node(node_).get<std::string>();
}

size_t JsonValue::size() const {
    if (!isArray()) fail("expected an array, got " + brief());
    return node(node_).size();
}

JsonValue JsonValue::at(size_t index) const {
    return {&node(node_)[index], path_ + "/" + std::to_string(index), *file_};
}

bool JsonValue::integer(long long& out) const {
    const json& j = node(node_);
    if (j.is_number_integer() && !j.is_number_unsigned()) {
        out = j.get<long long>();
        return true;
    }
    if (j.is_number_unsigned() && j.get<uint64_t>() <= uint64_t(std::numeric_limits<long long>::max())) {
        out = (long long)j.get<uint64_t>();
        return true;
    }
    return false;
}

bool JsonValue::unsignedInteger(uint64_t& out) const {
    const json& j = node(node_);
    if (j.is_number_unsigned()) {
        out = j.get<uint64_t>();
        return true;
    }
    if (j.is_number_integer() && j.get<long long>() >= 0) {
        out = uint64_t(j.get<long long>());
        return true;
    }
    return false;
}

std::vector<std::string> JsonValue::keys() const {
    std::vector<std::string> out;
    for (auto it = node(node_).begin(); it != node(node_).end(); ++it) out.push_back(it.key());
    return out;
}

std::optional<JsonValue> JsonValue::member(const std::string& key) const {
    const json& j = node(node_);
    const auto it = j.find(key);
    if (it == j.end()) return std::nullopt;
    return JsonValue(&*it, path_ + "/" + key, *file_);
}

JsonObject::JsonObject(const JsonValue& value) : value_(value) {
    if (!value.isObject()) value.fail("expected an object {...}, got " + value.brief());
}

std::optional<JsonValue> JsonObject::optional(const std::string& key) { return value_.member(key); }

JsonValue JsonObject::required(const std::string& key) {
    std::optional<JsonValue> v = optional(key);
    if (!v) {
        // A typo of the key is the likelier mistake than leaving it out: name both.
        for (const std::string& k : value_.keys())
            if (!didYouMean(k, {key}).empty())
                value_.member(k)->fail("unknown key \"" + excerpt(k) + "\"" + didYouMean(k, {key}) + " (\"" + key +
                                       "\" is required here)");
        value_.fail("missing required key \"" + key + "\"");
    }
    return *v;
}

void JsonObject::finish(const std::vector<std::string>& allowed) const {
    for (const std::string& key : value_.keys())
        if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
            value_.member(key)->fail("unknown key \"" + excerpt(key) + "\"" + didYouMean(key, allowed) +
                                     "; allowed here: " + joinQuoted(allowed));
}

struct JsonDocument::Impl {
    json root;
};

JsonDocument::JsonDocument(const std::string& text, std::string file) : impl_(std::make_unique<Impl>()), file_(std::move(file)) {
    try {
        impl_->root = json::parse(text, nullptr, true, /*ignore_comments=*/true);
    } catch (const json::parse_error& e) {
        throwSyntaxError(text, file_, e.byte, e.what());
    } catch (const json::out_of_range& e) {
        // A number literal too large for a double ("1e999"); nlohmann names the literal but
        // not where it is, so locate its first occurrence.
        const std::string what = e.what();
        const size_t open = what.find('\''), close = what.rfind('\'');
        const std::string literal = open < close ? what.substr(open + 1, close - open - 1) : "";
        const size_t at = literal.empty() ? std::string::npos : text.find(literal);
        throwSyntaxError(text, file_, at == std::string::npos ? 0 : at + 1,
                         ": number out of range (not a finite double): " + literal);
    }
}

JsonDocument::~JsonDocument() = default;

JsonValue JsonDocument::root() const { return {&impl_->root, "", file_}; }

void JsonDocument::applyOverride(const std::string& assignment) {
    const size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
        throw SceneError(file_, "--set \"" + excerpt(assignment) + "\": expected key.path=value");
    const std::string keyPath = assignment.substr(0, eq), text = assignment.substr(eq + 1);
    json value = json::parse(text, nullptr, false);
    if (value.is_discarded()) value = text;  // not JSON: a plain string such as a file name
    json* n = &impl_->root;
    std::stringstream keys(keyPath);
    std::string key;
    while (std::getline(keys, key, '.')) {
        if (key.empty()) throw SceneError(file_, "--set \"" + excerpt(assignment) + "\": empty key in the path");
        if (n->is_array()) {
            const bool isIndex = key.size() <= 18 && key.find_first_not_of("0123456789") == std::string::npos;
            if (!isIndex || std::stoull(key) >= n->size())
                throw SceneError(file_, "--set \"" + excerpt(assignment) + "\": \"" + excerpt(key) + "\" is not an index of that array (size " +
                                            std::to_string(n->size()) + ")");
            n = &(*n)[std::stoull(key)];
        } else {
            if (!n->is_object()) *n = json::object();
            n = &(*n)[key];
        }
    }
    *n = std::move(value);
}

}  // namespace penumbra
