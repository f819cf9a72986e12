// The scene file's JSON through RapidJSON's SAX reader (the one file that includes it); the trees
// are our own (json_node.h). Numbers arrive as their literal text and are converted on use
// (json_number.h: correctly rounded, as strtod: RapidJSON's own conversion is not), so a file
// gives the same doubles on every machine. The file is read in situ, from a copy of its text that
// the reader may write to (json_text.h): it then hands over strings and number literals where
// they lie instead of copying each onto its stack first (callgrind: a third of the parse
// thread's instructions). An element of "objects" in plain JSON, as large files are written, is
// scanned by TreeBuilder::scanMembers instead, in the same stream, into the same tree; RapidJSON
// reads any other, and reports every error.
#include "scene/json_document.h"

#define RAPIDJSON_SSE2
#include <rapidjson/error/en.h>
#include <rapidjson/memorystream.h>
#include <rapidjson/reader.h>
#include <rapidjson/stream.h>

#include <charconv>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <algorithm>
#include <type_traits>
#include <unordered_set>

#include "core/error.h"
#include "core/utf8.h"
#include "scene/element_pipeline.h"
#include "scene/json_node.h"
#include "scene/json_number.h"
#include "scene/json_text.h"

namespace penumbra {

namespace {

// The recursive reader (a third faster than the iterative one here) recurses once per nesting
// level only after our handler accepted the level, and the handler refuses past kMaxJsonDepth:
// so no file, however deep, can overflow the stack. UTF-8 is checked before, for the whole text
// (core/utf8.h), faster than the reader's per-character check.
constexpr unsigned kFlags = rapidjson::kParseCommentsFlag | rapidjson::kParseNumbersAsStringsFlag;

// Where a stream is, in bytes from its start.
size_t tell(const rapidjson::MemoryStream& s) { return s.Tell(); }
size_t tell(const rapidjson::InsituStringStream& s) { return size_t(s.src_ - s.head_); }

// Builds a tree from the reader's events; offsets are `base` plus the stream's position, which
// the reader leaves just past what it reports (hence the lengths below). Read in situ, a string
// begins one byte before the text the reader hands over; else it is found back from its closing
// quote. Reused from tree to tree: its lists keep their memory.
template <typename Stream>
class TreeBuilder {
  public:
    static constexpr bool kInsitu = std::is_same_v<Stream, rapidjson::InsituStringStream>;

    TreeBuilder(const Stream& stream, size_t base) : stream_(stream), base_(base) {}

    // The next value read becomes the root of `tree` (cleared).
    void start(JsonTree& tree) {
        tree_ = &tree;
        tree.clear();
        depth_ = 0;
    }
    JsonTree& tree() const { return *tree_; }
    const std::string& problem() const { return problem_; }
    size_t problemOffset() const { return problemOffset_; }
    size_t here() const { return base_ + tell(stream_); }
    // Where the number just read, whose literal of `n` bytes the reader handed over at `s`,
    // starts. In situ the reader moves the stream on only after the event (it reads a copy of
    // it), so the literal itself says where it is.
    size_t numberStart(const char* s, size_t n) const {
        if constexpr (kInsitu) {
            return base_ + size_t(s - stream_.head_);
        } else {
            return here() - n;
        }
    }
    // Where the string (or key) just read, whose text the reader handed over at `s`, starts: its
    // opening quote; without the text in place, the first quote before the closing one that no
    // backslash escapes.
    size_t stringStart(const char* s) const {
        if constexpr (kInsitu) {
            return base_ + size_t(s - stream_.head_) - 1;
        } else {
            const char* begin = stream_.begin_;
            const char* p = begin + tell(stream_) - 1;  // the closing quote
            while (p > begin) {
                --p;
                if (*p != '"') continue;
                size_t backslashes = 0;
                for (const char* q = p; q > begin && q[-1] == '\\'; --q) ++backslashes;
                if (backslashes % 2 == 0) break;
            }
            return base_ + size_t(p - begin);
        }
    }

    // A new value at the current place: the root, an array element, or the member of the pending key.
    JsonNode& value(JsonNode::Kind kind, size_t offset) {
        const uint32_t i = uint32_t(tree_->nodes.size());
        JsonNode& n = tree_->nodes.emplace_back();
        n.kind = kind;
        n.offset = offset;
        if (depth_ > 0) {
            const uint32_t parent = open_[depth_ - 1];
            std::vector<uint32_t>& siblings = lists_[depth_ - 1];
            n.parent = parent;
            n.index = uint32_t(siblings.size());
            if (tree_->nodes[parent].kind == JsonNode::Kind::Object) {
                n.key = key_;
                n.keyLength = keyLength_;
            }
            siblings.push_back(i);
        }
        return n;
    }
    bool open(JsonNode::Kind kind) { return openAt(kind, here() - 1); }
    bool openAt(JsonNode::Kind kind, size_t offset) {
        value(kind, offset);
        if (depth_ >= kMaxJsonDepth) return failAt(tooDeep(), here() - 1);
        if (open_.size() <= size_t(depth_)) {
            open_.resize(depth_ + 1);
            lists_.resize(depth_ + 1);
            keySets_.resize(depth_ + 1);
            keyFilters_.resize(depth_ + 1);
        }
        open_[depth_] = uint32_t(tree_->nodes.size() - 1);
        lists_[depth_].clear();
        keySets_[depth_].clear();
        keyFilters_[depth_] = 0;
        ++depth_;
        return true;
    }
    bool close() {
        --depth_;
        JsonNode& n = tree_->nodes[open_[depth_]];
        const std::vector<uint32_t>& list = lists_[depth_];
        n.firstChild = uint32_t(tree_->children.size());
        n.childCount = uint32_t(list.size());
        tree_->children.insert(tree_->children.end(), list.begin(), list.end());
        return true;
    }
    // Writes the child lists of the containers still open into the tree, as close() would: for a
    // tree handed over while its root is open (the top object, when "objects" begins).
    void publishOpen() {
        for (int d = 0; d < depth_; ++d) {
            JsonNode& n = tree_->nodes[open_[d]];
            n.firstChild = uint32_t(tree_->children.size());
            n.childCount = uint32_t(lists_[d].size());
            tree_->children.insert(tree_->children.end(), lists_[d].begin(), lists_[d].end());
        }
    }
    bool key(const char* s, rapidjson::SizeType n) {
        const std::string_view k(s, n);
        const std::vector<uint32_t>& siblings = lists_[depth_ - 1];
        std::unordered_set<std::string>& seen = keySets_[depth_ - 1];
        // A scan of the siblings while they are few, only when one of them may have the key: a
        // bit per key of its length and end characters says which cannot (a cone's six keys set
        // six bits; the scans spared were 0.17k of the reader's instructions per cone). Past that
        // a set, so that an object of 10^5 keys (materials) is not 10^10 compares.
        uint64_t& filter = keyFilters_[depth_ - 1];
        const uint64_t bit = uint64_t(1) << ((n * 5 + (n > 0 ? unsigned(s[0]) + 3 * unsigned(s[n - 1]) : 0)) & 63);
        const bool maybeSeen = (filter & bit) != 0;
        filter |= bit;
        constexpr size_t kScanLimit = 32;
        if (siblings.size() == kScanLimit)
            for (const uint32_t sibling : siblings) seen.emplace(tree_->key(tree_->nodes[sibling]));
        const bool duplicate = siblings.size() >= kScanLimit
                                   ? !seen.emplace(k).second
                                   : maybeSeen && std::any_of(siblings.begin(), siblings.end(), [&](uint32_t sibling) {
                                         return tree_->key(tree_->nodes[sibling]) == k;
                                     });
        if (duplicate) {
            const uint32_t first = *std::find_if(siblings.begin(), siblings.end(),
                                                 [&](uint32_t sibling) { return tree_->key(tree_->nodes[sibling]) == k; });
            return failAt(excerpt(JsonValue(*tree_, first).path(), 80) + ": duplicate key \"" + excerpt(std::string(k)) + "\"",
                          stringStart(s));
        }
        key_ = keep(s, n);
        keyLength_ = n;
        return true;
    }
    // The members of the object open at the top of this tree, from `p` just past its '{', in
    // situ and without RapidJSON: the plain JSON large files are made of (no comment, escape,
    // exponent or long number; nesting and everything else as RapidJSON reads it), as the
    // events would have built it. Returns where the object's '}' is, left for the reader to
    // consume; null, with the tree half built, at anything else, valid or not: the caller then
    // starts the tree again and RapidJSON reads the object, with its errors. The text ends in a
    // NUL, which every scan stops at. Callgrind, cones-L: the parse thread took 6.8k instructions
    // per cone, 62 % of them RapidJSON's; with the scan 5.1k, converting the fractions included.
    const char* scanMembers(const char* p) {
        static_assert(kInsitu, "the scan reads the in-situ text");
        p = skipSpace(p);
        if (*p == '}') return p;
        for (;;) {
            if (*p != '"') return nullptr;
            const char* const name = p + 1;
            const char* const nameEnd = stringEnd(name);
            if (!nameEnd || !key(name, rapidjson::SizeType(nameEnd - name))) return nullptr;
            p = skipSpace(nameEnd + 1);
            if (*p != ':') return nullptr;
            p = scanValue(skipSpace(p + 1));
            if (!p) return nullptr;
            p = skipSpace(p);
            if (*p == '}') return p;
            if (*p != ',') return nullptr;
            p = skipSpace(p + 1);
        }
    }

    bool fail(const std::string& problem) { return failAt(problem, here()); }
    bool failAt(const std::string& problem, size_t offset) {
        problem_ = problem;
        problemOffset_ = offset;
        return false;
    }

    // The reader's handler interface.
    bool Null() {
        value(JsonNode::Kind::Null, here() - 4);
        return true;
    }
    bool Bool(bool b) {
        value(JsonNode::Kind::Boolean, here() - (b ? 4 : 5)).flag = b;
        return true;
    }
    bool RawNumber(const char* s, rapidjson::SizeType n, bool) {
        // Kept as written; converted on use. RapidJSON has refused exponents beyond a double's range.
        JsonNode& node = value(JsonNode::Kind::Number, numberStart(s, n));
        node.text = keep(s, n);
        node.textLength = n;
        return true;
    }
    bool String(const char* s, rapidjson::SizeType n, bool) {
        JsonNode& node = value(JsonNode::Kind::String, stringStart(s));
        node.text = keep(s, n);
        node.textLength = n;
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
    static const char* skipSpace(const char* p) {
        while (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t') ++p;
        return p;
    }
    // The closing quote of the string whose text begins at `p`; null at an escape (RapidJSON
    // decodes those) or a control character (an error).
    static const char* stringEnd(const char* p) {
        for (;; ++p) {
            const unsigned char c = static_cast<unsigned char>(*p);
            if (c == '"') return p;
            if (c == '\\' || c < 0x20) return nullptr;
        }
    }
    static bool isDigit(char c) { return c >= '0' && c <= '9'; }
    size_t offsetOf(const char* p) const { return base_ + size_t(p - stream_.head_); }
    // The value at `p` into the tree; just past it, or null (see scanMembers).
    const char* scanValue(const char* p) {
        switch (*p) {
            case '{': {
                if (!openAt(JsonNode::Kind::Object, offsetOf(p))) return nullptr;
                const char* const end = scanMembers(p + 1);
                if (!end) return nullptr;
                close();
                return end + 1;
            }
            case '[': {
                if (!openAt(JsonNode::Kind::Array, offsetOf(p))) return nullptr;
                p = skipSpace(p + 1);
                if (*p != ']')
                    for (;;) {
                        p = scanValue(p);
                        if (!p) return nullptr;
                        p = skipSpace(p);
                        if (*p == ']') break;
                        if (*p != ',') return nullptr;
                        p = skipSpace(p + 1);
                    }
                close();
                return p + 1;
            }
            case '"': {
                const char* const end = stringEnd(p + 1);
                if (!end) return nullptr;
                JsonNode& node = value(JsonNode::Kind::String, offsetOf(p));
                node.text = p + 1;
                node.textLength = uint32_t(end - (p + 1));
                return end + 1;
            }
            case 't':
            case 'f':
            case 'n': {
                for (const char* literal : {"true", "false", "null"}) {
                    const size_t n = std::strlen(literal);
                    if (std::strncmp(p, literal, n) != 0) continue;
                    if (*p == 'n')
                        value(JsonNode::Kind::Null, offsetOf(p));
                    else
                        value(JsonNode::Kind::Boolean, offsetOf(p)).flag = *p == 't';
                    return p + n;
                }
                return nullptr;
            }
            default: {  // -?(0|[1-9][0-9]*)(.[0-9]+)?, short: it cannot be out of a double's range
                const bool negative = *p == '-';
                const char* q = p + negative;
                uint64_t mantissa = 0;  // of every digit, as parseJsonNumber counts them
                const char* const digits = q;
                if (*q == '0')
                    ++q;
                else if (isDigit(*q))
                    for (; isDigit(*q); ++q) mantissa = mantissa * 10 + unsigned(*q - '0');
                else
                    return nullptr;
                const bool fraction = *q == '.';
                const char* const fractionBegin = q + 1;
                if (fraction) {
                    if (!isDigit(*++q)) return nullptr;
                    for (; isDigit(*q); ++q) mantissa = mantissa * 10 + unsigned(*q - '0');
                }
                constexpr ptrdiff_t kLongest = 40;
                if (*q == 'e' || *q == 'E' || q - p > kLongest) return nullptr;
                JsonNode& node = value(JsonNode::Kind::Number, offsetOf(p));
                node.text = p;
                node.textLength = uint32_t(q - p);
                // Converted here, off the builder's thread (json_node.h), from the digits just
                // read where the fast path allows; a whole number stays a literal, for the
                // integer a parser may want of it.
                if (fraction) {
                    if (!exactDecimal(mantissa, size_t(q - digits) - 1, -int(q - fractionBegin), negative, node.number)) {
                        JsonNumber n;
                        if (!parseJsonNumber({p, size_t(q - p)}, n)) return nullptr;
                        node.number = n.value;
                    }
                    node.flag = true;
                }
                return q;
            }
        }
    }

    // Where the text the reader handed over stays: in situ, where it is; else a copy.
    const char* keep(const char* s, rapidjson::SizeType n) {
        if constexpr (kInsitu) return s;
        return tree_->chars.keep(s, n);
    }

    // The message for the container just added one level too deep: where it is, and the
    // innermost key on the way (a path of 64 indices alone would not say which key it is under).
    std::string tooDeep() const {
        const uint32_t deepest = uint32_t(tree_->nodes.size() - 1);
        std::string innermost;
        for (uint32_t n = deepest; n != JsonNode::kNone && innermost.empty(); n = tree_->nodes[n].parent)
            if (tree_->nodes[n].parent != JsonNode::kNone && tree_->nodes[tree_->nodes[n].parent].kind == JsonNode::Kind::Object)
                innermost = std::string(tree_->key(tree_->nodes[n]));
        return excerpt(JsonValue(*tree_, deepest).path(), 80) + ": nesting deeper than " + std::to_string(kMaxJsonDepth) +
               " levels" + (innermost.empty() ? "" : " (inside the value of \"" + excerpt(innermost, 40) + "\")");
    }

    const Stream& stream_;
    size_t base_;
    JsonTree* tree_ = nullptr;
    int depth_ = 0;
    std::vector<uint32_t> open_;               // the open containers, outermost first
    std::vector<std::vector<uint32_t>> lists_;  // their children so far
    std::vector<std::unordered_set<std::string>> keySets_;  // an object's keys, once it has many (key())
    std::vector<uint64_t> keyFilters_;                      // the bits of an object's keys so far (key())
    const char* key_ = nullptr;                 // the pending key
    uint32_t keyLength_ = 0;
    std::string problem_;
    size_t problemOffset_ = 0;
};

template <typename Builder>
[[noreturn]] void throwSyntaxError(const std::string& file, std::string_view text, const rapidjson::ParseResult& r,
                                   const Builder& builder) {
    if (r.Code() == rapidjson::kParseErrorTermination)
        throw SceneError(filePosition(file, text, builder.problemOffset()), builder.problem());
    // RapidJSON checks a number's exponent itself, even when it hands numbers over as text.
    if (r.Code() == rapidjson::kParseErrorNumberTooBig)
        throw SceneError(filePosition(file, text, r.Offset()), "number out of range (not a finite double)");
    std::string what = std::string("syntax error: ") + rapidjson::GetParseError_En(r.Code());
    if (!what.empty() && what.back() == '.') what.pop_back();
    throw SceneError(filePosition(file, text, r.Offset()), what);
}

// One value parsed on its own into `tree`: an override's value, or an element of "objects" read
// again from where it starts. Returns the offset just past it.
size_t parseValue(std::string_view text, size_t begin, const std::string& file, JsonTree& tree) {
    rapidjson::MemoryStream stream(text.data() + begin, text.size() - begin);
    TreeBuilder<rapidjson::MemoryStream> builder(stream, begin);
    builder.start(tree);
    rapidjson::Reader reader;
    const rapidjson::ParseResult r = reader.Parse<kFlags | rapidjson::kParseStopWhenDoneFlag>(stream, builder);
    if (!r) throwSyntaxError(file, text, r, builder);
    return builder.here();
}

// A --set override: the key path and the value (JSON, or the text as a string).
struct Override {
    std::string assignment;
    std::vector<std::string> path;
    std::string valueText;
    JsonTree value;
};

std::vector<std::unique_ptr<Override>> parseOverrides(const std::vector<std::string>& assignments, const std::string& file) {
    std::vector<std::unique_ptr<Override>> out;
    for (const std::string& a : assignments) {
        const size_t eq = a.find('=');
        if (eq == std::string::npos || eq == 0) throw SceneError(file, "--set \"" + excerpt(a) + "\": expected key.path=value");
        auto o = std::make_unique<Override>();
        o->assignment = a;
        // Every segment between dots is a key: "render.spp." and "render..spp" have an empty one.
        std::string pointer;
        for (size_t begin = 0;;) {
            const size_t dot = a.find('.', begin);
            const size_t end = std::min(dot, eq);
            if (end == begin)
                throw SceneError(file, "--set \"" + excerpt(a) + "\": an empty key in the path (a leading, trailing or doubled dot)");
            o->path.push_back(a.substr(begin, end - begin));
            pointer += "/" + o->path.back();
            if (dot >= eq) break;
            begin = dot + 1;
        }
        o->valueText = a.substr(eq + 1);
        if (firstInvalidUtf8(o->valueText) != std::string_view::npos)
            throw SceneError(file, "--set \"" + excerpt(a) + "\": " + excerpt(pointer, 80) + ": the value is not UTF-8 text");
        o->value.file = &file;
        bool json = true;
        try {
            const size_t end = parseValue(o->valueText, 0, file, o->value);
            // The whole text must be the value ("1 2" is not JSON).
            json = o->valueText.find_first_not_of(" \t\r\n", end) == std::string::npos;
        } catch (const SceneError&) {
            json = false;
        }
        if (!json) {  // not JSON: a plain string such as a file name
            o->value.clear();
            JsonNode& n = o->value.nodes.emplace_back();
            n.kind = JsonNode::Kind::String;
            n.text = o->valueText.data();
            n.textLength = uint32_t(o->valueText.size());
        }
        out.push_back(std::move(o));
    }
    return out;
}

bool isIndex(const std::string& key) { return !key.empty() && key.size() <= 18 && key.find_first_not_of("0123456789") == std::string::npos; }

// Gives node `n` of `tree` a new child list: its old children plus `extra` (appended, so the
// others' lists stay where they are).
void relink(JsonTree& tree, uint32_t n, const std::vector<uint32_t>& extra) {
    std::vector<uint32_t> list(tree.children.begin() + tree.nodes[n].firstChild,
                               tree.children.begin() + tree.nodes[n].firstChild + tree.nodes[n].childCount);
    list.insert(list.end(), extra.begin(), extra.end());
    tree.nodes[n].firstChild = uint32_t(tree.children.size());
    tree.nodes[n].childCount = uint32_t(list.size());
    tree.children.insert(tree.children.end(), list.begin(), list.end());
}

// Copies `from`'s nodes into `tree` as the value of node `at` (keeping at's key and place);
// the copies remember the override as their source, and view its strings (overrides outlive
// every tree of the read).
void graft(JsonTree& tree, uint32_t at, const JsonTree& from, const std::string& origin) {
    tree.origins.push_back(origin);
    const uint32_t source = uint32_t(tree.origins.size());
    const uint32_t nodeBase = uint32_t(tree.nodes.size()), childBase = uint32_t(tree.children.size());
    for (uint32_t c : from.children) tree.children.push_back(c + nodeBase);
    for (size_t i = 0; i < from.nodes.size(); ++i) {
        JsonNode n = from.nodes[i];
        n.source = source;
        n.firstChild += childBase;
        n.parent = i == 0 ? tree.nodes[at].parent : n.parent + nodeBase;
        tree.nodes.push_back(n);
    }
    // The root of the copy replaces node `at` in place; its children point back to it.
    JsonNode root = tree.nodes[nodeBase];
    root.key = tree.nodes[at].key;
    root.keyLength = tree.nodes[at].keyLength;
    root.index = tree.nodes[at].index;
    root.offset = tree.nodes[at].offset;
    tree.nodes[at] = root;
    for (uint32_t i = 0; i < root.childCount; ++i) tree.nodes[tree.children[root.firstChild + i]].parent = at;
}

// Applies path[from…] = value below node `start` of `tree`, as --set promises: array elements
// by index, missing object keys created, a non-object on the way replaced by an object.
void applyOverride(JsonTree& tree, uint32_t start, const Override& o, size_t from, const std::string& file) {
    uint32_t n = start;
    for (size_t i = from; i < o.path.size(); ++i) {
        const std::string& key = o.path[i];
        if (tree.nodes[n].kind == JsonNode::Kind::Array) {
            if (!isIndex(key) || std::stoull(key) >= tree.nodes[n].childCount)
                throw SceneError(file, "--set \"" + excerpt(o.assignment) + "\": \"" + excerpt(key) +
                                           "\" is not an index of that array (size " +
                                           std::to_string(tree.nodes[n].childCount) + ")");
            n = tree.child(tree.nodes[n], std::stoull(key));
            continue;
        }
        if (tree.nodes[n].kind != JsonNode::Kind::Object) {
            tree.nodes[n].kind = JsonNode::Kind::Object;
            tree.nodes[n].childCount = 0;
        }
        uint32_t member = tree.member(tree.nodes[n], key);
        if (member == JsonNode::kNone) {
            member = uint32_t(tree.nodes.size());
            JsonNode& m = tree.nodes.emplace_back();
            m.parent = n;
            m.index = tree.nodes[n].childCount;
            m.offset = tree.nodes[n].offset;
            m.key = key.data();  // the override's, which outlives the tree
            m.keyLength = uint32_t(key.size());
            relink(tree, n, {member});
        }
        n = member;
    }
    graft(tree, n, o.value, "--set " + o.assignment);
}

// The top-level reader, the reader's handler: routes events to the builder of the top object
// or to that of the current element of its "objects" array, which is built on its own and
// handed over (streamed), or remembered by where it starts in the text (buffered).
class SceneReader {
    using Builder = TreeBuilder<rapidjson::InsituStringStream>;

  public:
    // `insitu`: a copy of `text` followed by a NUL, which the reader writes into.
    SceneReader(std::string_view text, char* insitu, const std::string& file,
                const std::vector<std::unique_ptr<Override>>& overrides, bool buffered, SceneJsonHandler& handler)
        : text_(text), file_(file), overrides_(overrides), buffered_(buffered), handler_(handler),
          stream_(insitu), top_(stream_, 0), element_(stream_, 0),
          pipeline_([this](JsonTree& tree, size_t index) { deliverElement(tree, index); }, file, text) {
        top_.start(topTree_);
        for (JsonTree* t : {&topTree_, &elementTree_}) {
            t->file = &file;
            t->fileText = text;
        }
        elementTree_.rootPath = "/objects";
    }

    void read() {
        rapidjson::Reader reader;
        const rapidjson::ParseResult r = reader.Parse<kFlags | rapidjson::kParseInsituFlag>(stream_, *this);
        if (!r) throwSyntaxError(file_, text_, r, failed_ ? *failed_ : top_);
        pipeline_.finish();
        if (lateKey_ && !buffered_) throw ReadBuffered();
        if (deferred_) std::rethrow_exception(deferred_);
        if (pipeline_.deferred()) std::rethrow_exception(pipeline_.deferred());
        if (!sectionsDelivered_) deliverSections();
        for (Pending& p : pending_) {
            if (!p.own) {
                elementTree_.clear();
                elementTree_.rootIndex = p.index;
                parseValue(text_, p.span, file_, elementTree_);
                deliverElement(elementTree_, p.index);
            } else {
                deliverElement(*p.own, p.index);
            }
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
            if (nextIsObjects_ && split_) return check(top_, top_.failAt("duplicate key \"objects\"", top_.stringStart(s)));
        }
        Builder* b = target();
        return !b || check(*b, b->Key(s, n, copy));
    }
    bool Null() { return scalar([](Builder& b) { return b.Null(); }); }
    bool Bool(bool v) { return scalar([v](Builder& b) { return b.Bool(v); }); }
    bool RawNumber(const char* s, rapidjson::SizeType n, bool c) {
        return scalar([=](Builder& b) { return b.RawNumber(s, n, c); });
    }
    bool String(const char* s, rapidjson::SizeType n, bool c) { return scalar([=](Builder& b) { return b.String(s, n, c); }); }
    bool Int(int) { return true; }
    bool Uint(unsigned) { return true; }
    bool Int64(int64_t) { return true; }
    bool Uint64(uint64_t) { return true; }
    bool Double(double) { return true; }

  private:
    // An element of the buffered read: where it starts, or (a scalar, too small to find again) itself.
    struct Pending {
        size_t index = 0;
        size_t span = 0;
        std::unique_ptr<JsonTree> own;
    };

    // Where the current event's value goes: the element's builder inside "objects", none for an
    // element the buffered read builds later or for members after "objects" while streaming
    // (that read is abandoned), else the top object's.
    Builder* target() {
        if (inObjects_ && depth_ >= 2) return buildingElement_ ? &element_ : nullptr;
        if (lateKey_ && !buffered_) return nullptr;
        return &top_;
    }
    bool check(Builder& b, bool ok) {
        if (!ok) failed_ = &b;
        return ok;
    }
    bool fail(Builder& b, const std::string& problem) { return check(b, b.fail(problem)); }

    bool open(JsonNode::Kind kind) {
        if (depth_ == 0 && kind != JsonNode::Kind::Object)
            return check(top_, top_.failAt("/: expected an object {...} at the top of a scene file, got an array", top_.here() - 1));
        if (inObjects_ && depth_ == 2) startElement(false);
        ++depth_;
        Builder* b = target();
        if (b && b == &element_ && depth_ == 3 && kind == JsonNode::Kind::Object) return scanElement();
        if (b) return check(*b, b->open(kind));
        // Values no builder keeps (an element the buffered read builds later, keys after
        // "objects" in a read that will be repeated) still recurse in the reader: bound them too.
        if (depth_ > kMaxJsonDepth + 2)
            return fail(top_, "nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        return true;
    }
    // An element of "objects" that is an object: its members scanned (TreeBuilder::scanMembers)
    // and the reader moved on to its '}', or, where the scan gives up, read by RapidJSON.
    bool scanElement() {
        JsonTree& tree = element_.tree();
        if (!check(element_, element_.open(JsonNode::Kind::Object))) return false;
        if (const char* end = element_.scanMembers(stream_.src_)) {
            stream_.src_ = const_cast<char*>(end);
            return true;
        }
        element_.start(tree);
        return check(element_, element_.open(JsonNode::Kind::Object));
    }
    bool close() {
        Builder* b = target();
        --depth_;
        if (b) b->close();
        if (inObjects_ && depth_ == 2) endElement();
        return true;
    }
    template <typename Build>
    bool scalar(Build build) {
        const bool element = inObjects_ && depth_ == 2;
        if (element) startElement(true);
        Builder* b = target();
        if (b && !check(*b, build(*b))) return false;
        if (element) endElement();
        return true;
    }

    bool beginObjects() {
        split_ = true;
        inObjects_ = true;
        top_.value(JsonNode::Kind::Array, top_.here() - 1);  // the placeholder: elements are not kept
        depth_ = 2;
        if (!buffered_) {
            top_.publishOpen();  // the top object is complete but for keys after "objects", which abandon this read
            deliverSections();
        }
        return true;
    }
    void startElement(bool isScalar) {
        const size_t index = count_++;
        if (buffered_) {
            Pending p;
            p.index = index;
            if (isScalar) {
                p.own = std::make_unique<JsonTree>();
                p.own->file = &file_;
                p.own->fileText = text_;
                p.own->rootPath = "/objects";
                p.own->rootIndex = index;
                element_.start(*p.own);
            } else {
                p.span = element_.here() - 1;
            }
            buildingElement_ = isScalar;
            pending_.push_back(std::move(p));
            return;
        }
        buildingElement_ = !deferred_ && !replacedObjects_ && !pipeline_.failed();
        if (buildingElement_) element_.start(pipeline_.next(index));
    }
    void endElement() {
        if (buffered_ || !buildingElement_) return;
        buildingElement_ = false;
        pipeline_.commit();
    }
    void deliverElement(JsonTree& tree, size_t index) {
        for (const auto& o : overrides_)
            if (o->path.size() >= 2 && o->path[0] == "objects" && std::stoull(o->path[1]) == index)
                applyOverride(tree, 0, *o, 2, file_);
        handler_.object(JsonValue(tree, 0));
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
            applyOverride(topTree_, 0, *o, 0, file_);
        }
        try {
            handler_.sections(JsonValue(topTree_, 0));
        } catch (const SceneError&) {
            if (buffered_ || !split_) throw;
            deferred_ = std::current_exception();
        }
    }
    // The elements of a top-level "objects" that is not the file's split array (an override's).
    void deliverTopLevelObjects() {
        if (split_ && !replacedObjects_) return;
        const uint32_t objects = topTree_.nodes.empty() ? JsonNode::kNone : topTree_.member(topTree_.nodes[0], "objects");
        if (objects == JsonNode::kNone || topTree_.nodes[objects].kind != JsonNode::Kind::Array) return;
        for (uint32_t i = 0; i < topTree_.nodes[objects].childCount; ++i)
            handler_.object(JsonValue(topTree_, topTree_.child(topTree_.nodes[objects], i)));
    }

    std::string_view text_;
    const std::string& file_;
    const std::vector<std::unique_ptr<Override>>& overrides_;
    bool buffered_;
    SceneJsonHandler& handler_;
    rapidjson::InsituStringStream stream_;
    Builder top_, element_;
    const Builder* failed_ = nullptr;
    JsonTree topTree_, elementTree_;
    int depth_ = 0;
    bool nextIsObjects_ = false, split_ = false, inObjects_ = false, buildingElement_ = false;
    bool lateKey_ = false, sectionsDelivered_ = false, replacedObjects_ = false;
    size_t count_ = 0;
    std::vector<Pending> pending_;
    std::exception_ptr deferred_;
    ElementPipeline pipeline_;  // last: destroyed (its thread joined) before what it delivers to
};

}  // namespace

void readSceneJson(std::string_view text, const std::string& file, const std::vector<std::string>& overrides,
                   bool buffered, SceneJsonHandler& handler) {
    // Some editors begin UTF-8 files with a byte-order mark; it is no part of the JSON (RFC 8259
    // §8.1 lets a parser ignore it), and lines and columns count from after it, as editors show.
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    const std::unique_ptr<char[]> insitu = checkedInsituCopy(text, file);
    const auto parsed = parseOverrides(overrides, file);
    SceneReader reader(text, insitu.get(), file, parsed, buffered, handler);
    reader.read();
}

}  // namespace penumbra
