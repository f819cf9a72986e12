// The parsed JSON of a scene file, as json_document.cpp builds it from the parser's events: a
// flat tree, every node in one array, so that building and dropping the tree of one element of
// "objects" — a million times for a large file — reuses the same memory and allocates nothing.
// Immutable once finished. Each node knows its parent and its place in it (so a key path is
// computed only when an error needs it), its byte offset in the file (so an error can name the
// line and column), and where it came from (the file, or a --set override). Keys, strings and
// number literals are views: into the reader's in-situ copy of the file, into an override, or
// into the tree's own JsonChars where nothing else keeps them; all outlive the read. A number
// keeps its literal, converted when a parser asks for it (json_number.h: exactly as strtod) —
// but for one with a fraction in an element of "objects" that the reader scanned itself, which
// the reader's thread converts: it has the time, where the builder's is the longer
// (json_document.cpp). Internal to scene/: parsers see JsonValue (json_reader.h).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra {

struct JsonNode {
    enum class Kind : uint8_t { Null, Boolean, Number, String, Array, Object };
    static constexpr uint32_t kNone = ~0u;

    Kind kind = Kind::Null;
    bool flag = false;   // Boolean: its value; Number: `number` holds the value (the literal has a fraction)
    uint32_t source = 0; // 0: the file; k: the tree's origins[k - 1] (an override)
    const char* key = nullptr;   // this node's key in its parent Object
    const char* text = nullptr;  // a String's text, a Number's literal
    uint32_t keyLength = 0, textLength = 0;
    uint32_t parent = kNone;
    uint32_t index = 0;                      // position in the parent
    uint32_t firstChild = 0, childCount = 0; // in the tree's children (Array elements, Object members)
    size_t offset = 0;                       // byte offset in the file where the value starts
    double number = 0;                       // see flag
};

// Copies of the strings that have no other lasting place (a reader not in situ hands them over
// only for the moment of its event), in blocks that never move, so that nodes can point into
// them; clear() keeps the blocks for the next tree.
class JsonChars {
  public:
    const char* keep(const char* s, size_t n) {
        while (block_ < blocks_.size() && used_ + n > blocks_[block_].size) {
            ++block_;
            used_ = 0;
        }
        if (block_ == blocks_.size()) {
            const size_t size = std::max(kBlockSize, n);
            blocks_.push_back({std::make_unique<char[]>(size), size});
        }
        char* p = blocks_[block_].data.get() + used_;
        if (n > 0) std::memcpy(p, s, n);
        used_ += n;
        return p;
    }
    void clear() { block_ = used_ = 0; }

  private:
    static constexpr size_t kBlockSize = 4096;
    struct Block {
        std::unique_ptr<char[]> data;
        size_t size;
    };
    std::vector<Block> blocks_;
    size_t block_ = 0, used_ = 0;  // the block being filled, and how far
};

struct JsonTree {
    std::vector<JsonNode> nodes;     // nodes[0] is the root
    std::vector<uint32_t> children;  // node indices; each container's are contiguous
    JsonChars chars;                 // the strings no other place keeps
    std::string rootPath;            // the root's key path in the file ("", "/film", or "/objects" with…
    size_t rootIndex = kNoIndex;     // …the element's index, kept as a number: a path is made only for a message
    static constexpr size_t kNoIndex = ~size_t(0);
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
    std::string_view key(const JsonNode& n) const { return {n.key, n.keyLength}; }
    std::string_view string(const JsonNode& n) const { return {n.text, n.textLength}; }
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
