// The parsed JSON of a scene file, as json_document.cpp builds it from the parser's events: a
// flat tree, every node in one array and every string in one buffer, so that building and
// dropping the tree of one element of "objects" — a million times for a large file — reuses
// the same memory and allocates nothing. Immutable once finished. Each node knows its parent
// and its place in it (so a key path is computed only when an error needs it), its byte offset
// in the file (so an error can name the line and column), and where it came from (the file, or
// a --set override). A number keeps its literal, converted when a parser asks for it (json_number.h:
// exactly as strtod), so the reader's thread only copies it. Internal to scene/: parsers see
// JsonValue (json_reader.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra {

struct JsonNode {
    enum class Kind : uint8_t { Null, Boolean, Number, String, Array, Object };
    static constexpr uint32_t kNone = ~0u;

    Kind kind = Kind::Null;
    bool flag = false;   // Boolean
    uint32_t source = 0; // 0: the file; k: the tree's origins[k - 1] (an override)
    uint32_t keyBegin = 0, keyLength = 0;    // in the tree's chars: this node's key in its parent Object
    uint32_t textBegin = 0, textLength = 0;  // in the tree's chars: a String's text, a Number's literal
    uint32_t parent = kNone;
    uint32_t index = 0;                      // position in the parent
    uint32_t firstChild = 0, childCount = 0; // in the tree's children (Array elements, Object members)
    size_t offset = 0;                       // byte offset in the file where the value starts
};

struct JsonTree {
    std::vector<JsonNode> nodes;     // nodes[0] is the root
    std::vector<uint32_t> children;  // node indices; each container's are contiguous
    std::string chars;               // keys and strings
    std::string rootPath;            // the root's key path in the file ("", or "/objects/7")
    const std::string* file = nullptr;
    std::string_view fileText;       // the file's text, for line:column
    std::vector<std::string> origins;  // what produced nodes with source > 0 ("--set render.spp=0")

    void clear() {
        nodes.clear();
        children.clear();
        chars.clear();
        origins.clear();
    }
    const JsonNode& node(uint32_t i) const { return nodes[i]; }
    std::string_view key(const JsonNode& n) const { return {chars.data() + n.keyBegin, n.keyLength}; }
    std::string_view string(const JsonNode& n) const { return {chars.data() + n.textBegin, n.textLength}; }
    uint32_t child(const JsonNode& n, size_t i) const { return children[n.firstChild + i]; }
    // The member `name` of an Object node, or kNone.
    uint32_t member(const JsonNode& n, std::string_view name) const {
        for (uint32_t i = 0; i < n.childCount; ++i) {
            const uint32_t c = children[n.firstChild + i];
            if (key(nodes[c]) == name) return c;
        }
        return JsonNode::kNone;
    }
};

}  // namespace penumbra
