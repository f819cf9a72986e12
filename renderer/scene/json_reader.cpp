// JsonValue and JsonObject over the trees json_document.cpp builds.
#include "scene/json_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "scene/json_node.h"
#include "scene/json_number.h"

namespace penumbra {

namespace {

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

// JSON pointer escaping (RFC 6901): "~" → "~0", "/" → "~1".
std::string pointerToken(std::string_view key) {
    std::string out;
    for (char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
    return out;
}

// Compact JSON of a node, stopping once `out` is longer than `limit`.
void dump(const JsonTree& t, const JsonNode& n, std::string& out, size_t limit) {
    if (out.size() > limit) return;
    switch (n.kind) {
        case JsonNode::Kind::Null: out += "null"; break;
        case JsonNode::Kind::Boolean: out += n.flag ? "true" : "false"; break;
        case JsonNode::Kind::Number: out += std::string(t.string(n)); break;  // as written
        case JsonNode::Kind::String: out += "\"" + std::string(t.string(n).substr(0, limit)) + "\""; break;
        case JsonNode::Kind::Array:
        case JsonNode::Kind::Object: {
            const bool object = n.kind == JsonNode::Kind::Object;
            out += object ? '{' : '[';
            for (size_t i = 0; i < n.childCount && out.size() <= limit; ++i) {
                const JsonNode& c = t.node(t.child(n, i));
                if (i) out += ',';
                if (object) out += "\"" + std::string(t.key(c).substr(0, limit)) + "\":";
                dump(t, c, out, limit);
            }
            out += object ? '}' : ']';
            break;
        }
    }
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

const JsonNode& JsonValue::node() const { return tree_->nodes[node_]; }

std::string JsonValue::path() const {
    std::vector<uint32_t> chain;
    for (uint32_t n = node_; tree_->nodes[n].parent != JsonNode::kNone; n = tree_->nodes[n].parent) chain.push_back(n);
    std::string out = tree_->rootPath;
    if (tree_->rootIndex != JsonTree::kNoIndex) out += "/" + std::to_string(tree_->rootIndex);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        const JsonNode& n = tree_->nodes[*it];
        const bool member = tree_->nodes[n.parent].kind == JsonNode::Kind::Object;
        out += "/" + (member ? pointerToken(tree_->key(n)) : std::to_string(n.index));
    }
    return out.empty() ? "/" : out;
}

const std::string& JsonValue::file() const { return *tree_->file; }

std::string JsonValue::where() const {
    const std::string file = excerpt(*tree_->file, 100);
    const JsonNode& n = node();
    if (n.source > 0 || tree_->fileText.empty()) {
        const std::string origin = n.source > 0 ? tree_->origins[n.source - 1] : "its defaults";
        return file + " (" + excerpt(origin, 60) + ")";
    }
    return file + ":" + lineAndColumn(tree_->fileText, n.offset);
}

std::string lineAndColumn(std::string_view text, size_t offset) {
    size_t line = 1, column = 1;
    for (size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
            ++column;  // columns count characters, not the bytes of multi-byte ones
        }
    }
    return std::to_string(line) + ":" + std::to_string(column);
}

void JsonValue::fail(const std::string& what) const { throw SceneError(where() + ": " + excerpt(path(), 80), what); }

bool JsonValue::isString() const { return node().kind == JsonNode::Kind::String; }
bool JsonValue::isNumber() const { return node().kind == JsonNode::Kind::Number; }
bool JsonValue::isBoolean() const { return node().kind == JsonNode::Kind::Boolean; }
bool JsonValue::isArray() const { return node().kind == JsonNode::Kind::Array; }
bool JsonValue::isObject() const { return node().kind == JsonNode::Kind::Object; }
bool JsonValue::isNull() const { return node().kind == JsonNode::Kind::Null; }

std::string JsonValue::brief() const {
    std::string text;
    dump(*tree_, node(), text, 40);
    if (text.size() > 40) text = excerpt(text, 40);
    return text;
}

JsonNumber JsonValue::numberValue() const {
    JsonNumber n;
    if (node().flag) {  // converted by the reader: a literal with a fraction, so no integer
        n.value = node().number;
        return n;
    }
    if (!parseJsonNumber(tree_->string(node()), n)) fail("number out of range (not a finite double): " + brief());
    return n;
}

double JsonValue::number() const {
    if (!isNumber()) fail("expected a number, got " + brief());
    return numberValue().value;
}

bool JsonValue::boolean() const {
    if (!isBoolean()) fail("expected true or false, got " + brief());
    return node().flag;
}

std::string JsonValue::string() const {
    if (!isString()) fail("expected a string, got " + brief());
    const std::string_view s = tree_->string(node());
    // Strings name files and things: "\u0000" would cut a file name short where the system reads it.
    if (s.find('\0') != std::string_view::npos) fail("the string contains a NUL character (\\u0000), which no name or path can hold");
    return std::string(s);
}

size_t JsonValue::size() const {
    if (!isArray()) fail("expected an array, got " + brief());
    return node().childCount;
}

JsonValue JsonValue::at(size_t index) const { return {*tree_, tree_->child(node(), index)}; }

bool JsonValue::integer(long long& out) const {
    if (!isNumber()) return false;
    const JsonNumber n = numberValue();
    if (n.isSigned) {
        out = n.signedValue;
        return true;
    }
    if (n.isUnsigned && n.unsignedValue <= uint64_t(std::numeric_limits<long long>::max())) {
        out = (long long)n.unsignedValue;
        return true;
    }
    return false;
}

bool JsonValue::unsignedInteger(uint64_t& out) const {
    if (!isNumber()) return false;
    const JsonNumber n = numberValue();
    if (n.isUnsigned) {
        out = n.unsignedValue;
        return true;
    }
    if (n.isSigned && n.signedValue >= 0) {
        out = uint64_t(n.signedValue);
        return true;
    }
    return false;
}

std::vector<std::string> JsonValue::keys() const {
    std::vector<std::string> out;
    for (size_t i = 0; i < memberCount(); ++i) out.emplace_back(keyAt(i));
    return out;
}

size_t JsonValue::memberCount() const { return node().kind == JsonNode::Kind::Object ? node().childCount : 0; }

std::string_view JsonValue::keyAt(size_t i) const { return tree_->key(tree_->node(tree_->child(node(), i))); }
JsonValue JsonValue::memberAt(size_t i) const { return {*tree_, tree_->child(node(), i)}; }

std::optional<JsonValue> JsonValue::member(const std::string& key) const {
    if (node().kind != JsonNode::Kind::Object) return std::nullopt;
    const uint32_t m = tree_->member(node(), key);
    if (m == JsonNode::kNone) return std::nullopt;
    return JsonValue(*tree_, m);
}

JsonObject::JsonObject(const JsonValue& value) : value_(value) {
    if (!value.isObject()) value.fail("expected an object {...}, got " + value.brief());
}

JsonValue JsonObject::required(const std::string& key) const {
    std::optional<JsonValue> v = optional(key);
    if (!v) {
        // A typo of the key is the likelier mistake than leaving it out: name both.
        for (size_t i = 0; i < value_.memberCount(); ++i) {
            const std::string k(value_.keyAt(i));
            if (!didYouMean(k, {key}).empty())
                value_.member(k)->fail("unknown key \"" + excerpt(k) + "\"" + didYouMean(k, {key}) + " (\"" + key +
                                       "\" is required here)");
        }
        value_.fail("missing required key \"" + key + "\"");
    }
    return *v;
}

void JsonObject::finish(const std::vector<std::string>& allowed) const {
    for (size_t i = 0; i < value_.memberCount(); ++i) {
        const std::string key(value_.keyAt(i));
        if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
            value_.member(key)->fail("unknown key \"" + excerpt(key) + "\"" + didYouMean(key, allowed) +
                                     "; allowed here: " + joinQuoted(allowed));
    }
}

}  // namespace penumbra
