// JsonNode: one parsed JSON value of a scene file, as json_document.cpp builds it from the
// parser's events. Immutable once its tree is finished. Each node knows its parent and its place
// in it (so a key path is computed only when an error needs it) and its byte offset in the file
// (so an error can name the line and column). Numbers keep the double
// strtod would give and, when written as a whole number that fits, the exact integer. Internal
// to scene/: parsers see JsonValue (json_reader.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace penumbra {

struct JsonTree;

struct JsonNode {
    enum class Kind : uint8_t { Null, Boolean, Number, String, Array, Object };
    enum class Integer : uint8_t { None, Signed, Unsigned };  // how a whole number fits

    Kind kind = Kind::Null;
    Integer integer = Integer::None;
    bool flag = false;       // Boolean
    double number = 0;       // Number
    int64_t signedValue = 0;     // Integer::Signed
    uint64_t unsignedValue = 0;  // Integer::Unsigned
    std::string text;            // String
    std::string key;             // this node's key in its parent Object
    std::vector<JsonNode> items; // Array elements, Object members in file order
    const JsonNode* parent = nullptr;
    const JsonTree* tree = nullptr;  // set on every node once the tree is finished
    size_t index = 0;                // position in the parent
    size_t offset = 0;               // byte offset in the file where the value starts

    const JsonNode* member(const std::string& name) const {
        for (const JsonNode& m : items)
            if (m.key == name) return &m;
        return nullptr;
    }
};

// A tree of nodes and where it sits: its root's key path in the file ("" for the whole file,
// "/objects/7" for an element parsed on its own), the file's name and its text (for line:column).
struct JsonTree {
    JsonNode root;
    std::string rootPath;
    const std::string* file = nullptr;
    const std::string* text = nullptr;  // null when the tree did not come from the file (--set)
    std::string origin;                 // what to name instead of a line, e.g. "--set render.spp=0"
};

}  // namespace penumbra
