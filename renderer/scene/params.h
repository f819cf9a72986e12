// Params: reads one JSON object of a scene file through its parameter tables (param_spec.h):
// every key a parser asks for must be in the tables, its value is checked against the kind and
// range the table states (so the documented range is the enforced one), an absent key gets the
// table's default, and finish() rejects every key the tables do not list — with a did-you-mean
// when a known key is one or two edits away. JSON null counts as absent: `--set key=null`
// restores a default.
// Numbers are checked as the float they become: a value that overflows a float, or is so small
// that it would be a denormal, is refused with the key path and the allowed range.
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "math/color.h"
#include "math/vec3.h"
#include "scene/json_reader.h"
#include "scene/param_spec.h"

namespace penumbra {

class Params {
  public:
    // `tables`: the tables whose keys this object takes; `excluded`: keys of those tables that
    // do not apply here (e.g. a texture's "colors" where a number is textured).
    Params(const JsonValue& value, std::initializer_list<const TypeSpec*> tables,
           std::vector<std::string> excluded = {});
    Params(const Params&) = delete;  // rows_ may point into the object itself
    Params& operator=(const Params&) = delete;

    bool has(std::string_view key);
    // The value of `key` when given; fails at the object when a required key is missing.
    std::optional<JsonValue> value(std::string_view key);

    float number(std::string_view key);
    long long integer(std::string_view key);
    uint64_t unsignedInteger(std::string_view key);
    bool boolean(std::string_view key);
    std::string string(std::string_view key);
    std::string choice(std::string_view key);
    Vec3 vector(std::string_view key);
    Color color(std::string_view key);

    // The table row of `key` (a parser bug, checked, if no table lists it).
    const Param& row(std::string_view key) const;
    const JsonValue& self() const { return object_.value(); }
    [[noreturn]] void fail(const std::string& what) const { object_.value().fail(what); }
    // Rejects every key that is not in the tables (or is excluded).
    void finish() const;

    // The checks of one value against one parameter, for values inside arrays and the like.
    static float number(const JsonValue& v, const Param& p);
    static long long integer(const JsonValue& v, const Param& p);
    static Vec3 vector(const JsonValue& v);
    static Color color(const JsonValue& v, const Param& p);

  private:
    static constexpr size_t kNoMember = ~size_t(0);
    // row(key), and the index of the member that has the key (kNoMember when none has).
    const Param& row(std::string_view key, size_t& member) const;
    // The value of `member` (kNoMember: absent), whose row is `p`.
    std::optional<JsonValue> value(const Param& p, size_t member);
    const Param* tableRow(std::string_view key) const;  // null when no table (or an exclusion) has it

    JsonObject object_;
    // Each member's table row, found once (nullptr: a key the tables do not allow), so a parser's
    // reads compare pointers rather than strings. Inline for the usual handful of keys.
    static constexpr size_t kInlineMembers = 16;
    const Param* inlineRows_[kInlineMembers];
    std::vector<const Param*> moreRows_;
    const Param* const* rows_ = nullptr;
    bool unknownKey_ = false;
    static constexpr size_t kMaxTables = 4;
    const TypeSpec* tableList_[kMaxTables];
    size_t tableCount_ = 0;
    const TypeSpec* const* tablesBegin() const { return tableList_; }
    const TypeSpec* const* tablesEnd() const { return tableList_ + tableCount_; }
    std::vector<std::string> excluded_;
};

// A float from a JSON number, or a failure at `v` saying what `expected` allows: non-finite as
// a float, or denormal.
float checkedFloat(const JsonValue& v, double x, const char* expected);

}  // namespace penumbra
