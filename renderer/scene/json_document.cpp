// The scene file's JSON through RapidJSON's SAX reader (the one file that includes it); the trees
// are our own (json_node.h). Numbers arrive as their literal text and are converted here with
// std::from_chars (correctly rounded, as strtod: RapidJSON's own conversion is not), so a file
// gives the same doubles on every machine.
#include "scene/json_document.h"

#define RAPIDJSON_SSE2
#include <rapidjson/error/en.h>
#include <rapidjson/reader.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <sstream>

#include "core/error.h"
#include "scene/json_node.h"

namespace penumbra {

namespace {

constexpr unsigned kFlags = rapidjson::kParseCommentsFlag | rapidjson::kParseIterativeFlag |
                            rapidjson::kParseValidateEncodingFlag | rapidjson::kParseNumbersAsStringsFlag;

// Sets parent, index and tree on every node below `node` whose tree is not set yet (nodes copied
// from an override keep theirs, so their errors name the override).
void finish(JsonNode& node, const JsonTree* tree) {
    if (!node.tree) node.tree = tree;
    for (size_t i = 0; i < node.items.size(); ++i) {
        JsonNode& child = node.items[i];
        child.parent = &node;
        child.index = i;
        finish(child, tree);
    }
}

// "file:line:column" of byte `offset` of `text`.
std::string position(const std::string& file, const std::string& text, size_t offset) {
    size_t line = 1, lineStart = 0;
    for (size_t i = 0; i < offset && i < text.size(); ++i)
        if (text[i] == '\n') {
            ++line;
            lineStart = i + 1;
        }
    return excerpt(file, 200) + ":" + std::to_string(line) + ":" + std::to_string(offset - lineStart + 1);
}

// A JSON number literal as a node's value: the double strtod gives, and the exact integer when
// the literal is a whole number that fits. False when it is beyond a double's range.
bool setNumber(const char* s, size_t n, JsonNode& node) {
    node.kind = JsonNode::Kind::Number;
    const char* end = s + n;
    if (std::from_chars(s, end, node.number).ec != std::errc()) {
        const std::string literal(s, n);  // out of range: strtod tells overflow from underflow
        node.number = std::strtod(literal.c_str(), nullptr);
        if (!std::isfinite(node.number)) return false;
    }
    bool integral = true;
    for (const char* p = s; p != end; ++p) integral = integral && *p != '.' && *p != 'e' && *p != 'E';
    if (!integral) return true;
    if (*s == '-') {
        if (std::from_chars(s, end, node.signedValue).ec == std::errc()) node.integer = JsonNode::Integer::Signed;
    } else if (std::from_chars(s, end, node.unsignedValue).ec == std::errc()) {
        node.integer = JsonNode::Integer::Unsigned;
    }
    return true;
}

// Builds trees from the reader's events. Offsets are `base` plus the stream's position, which
// the iterative reader leaves at a bracket, a number's or a string's first character when it
// reports them, and just past a null or a boolean (hence their lengths below).
class TreeBuilder {
  public:
    TreeBuilder(const rapidjson::StringStream& stream, size_t base) : stream_(stream), base_(base) {}

    // The next value read becomes `root`.
    void start(JsonNode& root) {
        root_ = &root;
        stack_.clear();
    }
    const std::string& problem() const { return problem_; }
    size_t problemOffset() const { return problemOffset_; }

    size_t here() const { return base_ + stream_.Tell(); }

    // A new value at the current place: the root, an array element, or the member of the pending key.
    JsonNode* value(JsonNode::Kind kind, size_t offset) {
        JsonNode* n;
        if (stack_.empty()) {
            n = root_;
        } else {
            JsonNode& parent = *stack_.back();
            parent.items.emplace_back();
            n = &parent.items.back();
            if (parent.kind == JsonNode::Kind::Object) n->key = std::move(key_);
        }
        n->kind = kind;
        n->offset = offset;
        return n;
    }
    bool scalar(JsonNode::Kind kind, size_t length, JsonNode** out = nullptr) {
        JsonNode* n = value(kind, here() - length);
        if (out) *out = n;
        return true;
    }
    bool open(JsonNode::Kind kind) {
        if (int(stack_.size()) >= kMaxJsonDepth) return fail("nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        stack_.push_back(value(kind, here()));
        return true;
    }
    bool key(const char* s, rapidjson::SizeType n) {
        key_.assign(s, n);
        for (const JsonNode& m : stack_.back()->items)
            if (m.key == key_) return fail("duplicate key \"" + excerpt(key_) + "\"");
        return true;
    }
    bool close() {
        stack_.pop_back();
        return true;
    }
    bool fail(const std::string& problem) { return failAt(problem, here()); }
    bool failAt(const std::string& problem, size_t offset) {
        problem_ = problem;
        problemOffset_ = offset;
        return false;
    }

    // The reader's handler interface.
    bool Null() { return scalar(JsonNode::Kind::Null, 4); }
    bool Bool(bool b) {
        JsonNode* n;
        scalar(JsonNode::Kind::Boolean, b ? 4 : 5, &n);
        n->flag = b;
        return true;
    }
    bool RawNumber(const char* s, rapidjson::SizeType n, bool) {
        JsonNode* node;
        scalar(JsonNode::Kind::Number, 0, &node);
        if (!setNumber(s, n, *node))
            return failAt("number out of range (not a finite double): " + excerpt(std::string(s, n)), node->offset);
        return true;
    }
    bool String(const char* s, rapidjson::SizeType n, bool) {
        JsonNode* node;
        scalar(JsonNode::Kind::String, 0, &node);
        node->text.assign(s, n);
        return true;
    }
    bool StartObject() { return open(JsonNode::Kind::Object); }
    bool Key(const char* s, rapidjson::SizeType n, bool) { return key(s, n); }
    bool EndObject(rapidjson::SizeType) { return close(); }
    bool StartArray() { return open(JsonNode::Kind::Array); }
    bool EndArray(rapidjson::SizeType) { return close(); }
    // Unused with kParseNumbersAsStringsFlag.
    bool Int(int) { return true; }
    bool Uint(unsigned) { return true; }
    bool Int64(int64_t) { return true; }
    bool Uint64(uint64_t) { return true; }
    bool Double(double) { return true; }

  private:
    const rapidjson::StringStream& stream_;
    size_t base_;
    JsonNode* root_ = nullptr;
    std::vector<JsonNode*> stack_;
    std::string key_;
    std::string problem_;
    size_t problemOffset_ = 0;
};

[[noreturn]] void throwSyntaxError(const std::string& file, const std::string& text, const rapidjson::ParseResult& r,
                                   const TreeBuilder& builder) {
    if (r.Code() == rapidjson::kParseErrorTermination)
        throw SceneError(position(file, text, builder.problemOffset()), builder.problem());
    // RapidJSON checks a number's exponent itself, even when it hands numbers over as text.
    if (r.Code() == rapidjson::kParseErrorNumberTooBig)
        throw SceneError(position(file, text, r.Offset()), "number out of range (not a finite double)");
    std::string what = std::string("syntax error: ") + rapidjson::GetParseError_En(r.Code());
    if (!what.empty() && what.back() == '.') what.pop_back();
    throw SceneError(position(file, text, r.Offset()), what);
}

// One value parsed on its own: an override's value, or an element of "objects" read again.
// Returns the offset just past it.
size_t parseValue(const std::string& text, size_t begin, const std::string& file, JsonTree& tree) {
    rapidjson::StringStream stream(text.c_str() + begin);
    TreeBuilder builder(stream, begin);
    builder.start(tree.root);
    rapidjson::Reader reader;
    const rapidjson::ParseResult r = reader.Parse<kFlags | rapidjson::kParseStopWhenDoneFlag>(stream, builder);
    if (!r) throwSyntaxError(file, text, r, builder);
    finish(tree.root, &tree);
    return builder.here();
}

// A --set override: the key path and the value (JSON, or the text as a string).
struct Override {
    std::string assignment;
    std::vector<std::string> path;
    JsonTree value;
};

std::vector<std::unique_ptr<Override>> parseOverrides(const std::vector<std::string>& assignments, const std::string& file) {
    std::vector<std::unique_ptr<Override>> out;
    for (const std::string& a : assignments) {
        const size_t eq = a.find('=');
        if (eq == std::string::npos || eq == 0) throw SceneError(file, "--set \"" + excerpt(a) + "\": expected key.path=value");
        auto o = std::make_unique<Override>();
        o->assignment = a;
        std::stringstream keys(a.substr(0, eq));
        for (std::string key; std::getline(keys, key, '.');) {
            if (key.empty()) throw SceneError(file, "--set \"" + excerpt(a) + "\": empty key in the path");
            o->path.push_back(key);
        }
        const std::string text = a.substr(eq + 1);
        o->value.file = &file;
        o->value.origin = "--set " + a;
        try {
            const size_t end = parseValue(text, 0, file, o->value);
            // The whole text must be the value ("1 2" is not JSON): anything after it makes it a string.
            if (text.find_first_not_of(" \t\r\n", end) != std::string::npos) throw SceneError(file, "");
        } catch (const SceneError&) {
            o->value.root = JsonNode();
            o->value.root.kind = JsonNode::Kind::String;  // not JSON: a plain string such as a file name
            o->value.root.text = text;
            o->value.root.tree = nullptr;
            finish(o->value.root, &o->value);
        }
        out.push_back(std::move(o));
    }
    return out;
}

bool isIndex(const std::string& key) { return !key.empty() && key.size() <= 18 && key.find_first_not_of("0123456789") == std::string::npos; }

// Applies path[from…] = value below `node`, as --set promises: array elements by index, missing
// object keys created, a non-object on the way replaced by an object.
void applyOverride(JsonNode& start, const Override& o, size_t from, const std::string& file) {
    JsonNode* n = &start;
    for (size_t i = from; i < o.path.size(); ++i) {
        const std::string& key = o.path[i];
        if (n->kind == JsonNode::Kind::Array) {
            if (!isIndex(key) || std::stoull(key) >= n->items.size())
                throw SceneError(file, "--set \"" + excerpt(o.assignment) + "\": \"" + excerpt(key) +
                                           "\" is not an index of that array (size " + std::to_string(n->items.size()) + ")");
            n = &n->items[std::stoull(key)];
            continue;
        }
        if (n->kind != JsonNode::Kind::Object) {
            const std::string keep = n->key;
            *n = JsonNode();
            n->key = keep;
            n->kind = JsonNode::Kind::Object;
        }
        JsonNode* member = nullptr;
        for (JsonNode& m : n->items)
            if (m.key == key) member = &m;
        if (!member) {
            n->items.emplace_back();
            member = &n->items.back();
            member->key = key;
        }
        n = member;
    }
    const std::string keep = n->key;
    *n = o.value.root;
    n->key = keep;
}

// The top-level reader, the reader's handler: routes events to the builder of the top object
// or to that of the current element of its "objects" array, which is built on its own and
// handed over (streamed), or remembered by where it starts in the text (buffered).
class SceneReader {
  public:
    SceneReader(const std::string& text, const std::string& file, const std::vector<std::unique_ptr<Override>>& overrides,
                bool buffered, SceneJsonHandler& handler)
        : text_(text), file_(file), overrides_(overrides), buffered_(buffered), handler_(handler), stream_(text.c_str()),
          top_(stream_, 0), element_(stream_, 0) {
        topTree_.file = elementTree_.file = &file;
        topTree_.text = elementTree_.text = &text;
        top_.start(topTree_.root);
    }

    void read() {
        rapidjson::Reader reader;
        const rapidjson::ParseResult r = reader.Parse<kFlags>(stream_, *this);
        if (!r) throwSyntaxError(file_, text_, r, failed_ ? *failed_ : top_);
        if (lateKey_ && !buffered_) throw ReadBuffered();
        if (deferred_) std::rethrow_exception(deferred_);
        if (!sectionsDelivered_) deliverSections();
        for (Pending& p : pending_) {
            if (!p.tree) {
                elementTree_.root = JsonNode();
                elementTree_.rootPath = "/objects/" + std::to_string(p.index);
                parseValue(text_, p.span, file_, elementTree_);
                p.tree = &elementTree_;
            }
            deliverElement(*p.tree, p.index);
        }
        deliverTopLevelObjects();
        if (split_ && !replacedObjects_)
            for (const auto& o : overrides_)
                if (o->path.size() >= 2 && o->path[0] == "objects" && std::stoull(o->path[1]) >= count_)
                    throw SceneError(file_, "--set \"" + excerpt(o->assignment) + "\": \"" + excerpt(o->path[1]) +
                                                "\" is not an index of that array (size " + std::to_string(count_) + ")");
    }

    bool StartObject() { return open(JsonNode::Kind::Object); }
    bool StartArray() {
        if (depth_ == 1 && nextIsObjects_ && !split_) return beginObjects();
        return open(JsonNode::Kind::Array);
    }
    bool EndObject(rapidjson::SizeType) { return close(); }
    bool EndArray(rapidjson::SizeType) {
        if (inObjects_ && depth_ == 2) {  // the end of "objects"
            inObjects_ = false;
            depth_ = 1;
            return true;
        }
        return close();
    }
    bool Key(const char* s, rapidjson::SizeType n, bool copy) {
        if (depth_ == 1) {
            nextIsObjects_ = std::string_view(s, n) == "objects";
            if (split_) lateKey_ = true;  // a key after "objects"
            if (nextIsObjects_ && split_) return fail(top_, "duplicate key \"objects\"");
        }
        TreeBuilder* b = target();
        return !b || check(*b, b->Key(s, n, copy));
    }
    bool Null() { return scalar([](TreeBuilder& b) { return b.Null(); }); }
    bool Bool(bool v) { return scalar([v](TreeBuilder& b) { return b.Bool(v); }); }
    bool RawNumber(const char* s, rapidjson::SizeType n, bool c) {
        return scalar([=](TreeBuilder& b) { return b.RawNumber(s, n, c); });
    }
    bool String(const char* s, rapidjson::SizeType n, bool c) { return scalar([=](TreeBuilder& b) { return b.String(s, n, c); }); }
    bool Int(int) { return true; }
    bool Uint(unsigned) { return true; }
    bool Int64(int64_t) { return true; }
    bool Uint64(uint64_t) { return true; }
    bool Double(double) { return true; }

  private:
    struct Pending {
        size_t index;
        size_t span = 0;           // where an element to be read again starts
        JsonTree* tree = nullptr;  // or the element, built already (a scalar)
        std::unique_ptr<JsonTree> own;
    };

    // Where the current event's value goes: the element's builder inside "objects", none for an
    // element the buffered read builds later or for members after "objects" while streaming
    // (that read is abandoned), else the top object's.
    TreeBuilder* target() {
        if (inObjects_ && depth_ >= 2) return buildingElement_ ? &element_ : nullptr;
        if (lateKey_ && !buffered_) return nullptr;
        return &top_;
    }
    bool check(TreeBuilder& b, bool ok) {
        if (!ok) failed_ = &b;
        return ok;
    }
    bool fail(TreeBuilder& b, const std::string& problem) { return check(b, b.fail(problem)); }

    bool open(JsonNode::Kind kind) {
        const bool element = inObjects_ && depth_ == 2;
        if (element) startElement(false);
        ++depth_;
        TreeBuilder* b = target();
        return !b || check(*b, b->open(kind));
    }
    bool close() {
        TreeBuilder* b = target();
        --depth_;
        if (b) b->close();
        if (inObjects_ && depth_ == 2) endElement();
        return true;
    }
    template <typename Build>
    bool scalar(Build build) {
        const bool element = inObjects_ && depth_ == 2;
        if (element) startElement(true);
        TreeBuilder* b = target();
        if (b && !check(*b, build(*b))) return false;
        if (element) endElement();
        return true;
    }

    bool beginObjects() {
        split_ = true;
        inObjects_ = true;
        top_.value(JsonNode::Kind::Array, top_.here());  // the placeholder: elements are not kept
        depth_ = 2;
        if (!buffered_) deliverSections();
        return true;
    }
    void startElement(bool isScalar) {
        const size_t index = count_++;
        if (buffered_) {
            Pending p{index};
            if (isScalar) {  // too small to find again: built now
                p.own = std::make_unique<JsonTree>(JsonTree{JsonNode(), "/objects/" + std::to_string(index), &file_, &text_, ""});
                p.tree = p.own.get();
                element_.start(p.tree->root);
                buildingElement_ = true;
            } else {
                p.span = element_.here();
                buildingElement_ = false;
            }
            pending_.push_back(std::move(p));
            return;
        }
        buildingElement_ = !deferred_ && !replacedObjects_;
        if (!buildingElement_) return;
        elementTree_.root = JsonNode();
        elementTree_.rootPath = "/objects/" + std::to_string(index);
        element_.start(elementTree_.root);
    }
    void endElement() {
        if (buffered_ || !buildingElement_) return;
        buildingElement_ = false;
        try {
            deliverElement(elementTree_, count_ - 1);
        } catch (const SceneError&) {
            deferred_ = std::current_exception();  // real unless a later key makes the read buffered
        }
    }
    void deliverElement(JsonTree& tree, size_t index) {
        finish(tree.root, &tree);
        for (const auto& o : overrides_)
            if (o->path.size() >= 2 && o->path[0] == "objects" && std::stoull(o->path[1]) == index) {
                applyOverride(tree.root, *o, 2, file_);
                finish(tree.root, &tree);
            }
        handler_.object(JsonValue(tree.root));
    }
    void deliverSections() {
        sectionsDelivered_ = true;
        for (const auto& o : overrides_) {
            if (o->path[0] == "objects" && o->path.size() >= 2 && split_) {
                if (!isIndex(o->path[1]))
                    throw SceneError(file_, "--set \"" + excerpt(o->assignment) + "\": \"" + excerpt(o->path[1]) +
                                                "\" is not an index of the objects array");
                continue;
            }
            if (o->path.size() == 1 && o->path[0] == "objects") replacedObjects_ = true;
            applyOverride(topTree_.root, *o, 0, file_);
        }
        finish(topTree_.root, &topTree_);
        try {
            handler_.sections(JsonValue(topTree_.root));
        } catch (const SceneError&) {
            if (buffered_ || !split_) throw;
            deferred_ = std::current_exception();
        }
    }
    // The elements of a top-level "objects" that is not the file's split array (an override's).
    void deliverTopLevelObjects() {
        if (split_ && !replacedObjects_) return;
        const JsonNode* objects = topTree_.root.member("objects");
        if (!objects || objects->kind != JsonNode::Kind::Array) return;
        for (const JsonNode& e : objects->items) handler_.object(JsonValue(e));
    }

    const std::string& text_;
    const std::string& file_;
    const std::vector<std::unique_ptr<Override>>& overrides_;
    bool buffered_;
    SceneJsonHandler& handler_;
    rapidjson::StringStream stream_;
    TreeBuilder top_, element_;
    const TreeBuilder* failed_ = nullptr;
    JsonTree topTree_, elementTree_;
    int depth_ = 0;
    bool nextIsObjects_ = false, split_ = false, inObjects_ = false, buildingElement_ = false;
    bool lateKey_ = false, sectionsDelivered_ = false, replacedObjects_ = false;
    size_t count_ = 0;
    std::vector<Pending> pending_;
    std::exception_ptr deferred_;
};

}  // namespace

void readSceneJson(const std::string& text, const std::string& file, const std::vector<std::string>& overrides,
                   bool buffered, SceneJsonHandler& handler) {
    const auto parsed = parseOverrides(overrides, file);
    SceneReader reader(text, file, parsed, buffered, handler);
    reader.read();
}

}  // namespace penumbra
