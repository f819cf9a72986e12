#include "scene/params.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "core/check.h"
#include "core/error.h"

namespace penumbra {

namespace {

// "a number > 0", "an integer 1…65536": what an error says was expected.
std::string expected(const Param& p) {
    const std::string t = p.valueDescription();
    const bool vowel = !t.empty() && std::string("aeiou").find(t[0]) != std::string::npos;
    return (vowel ? "an " : "a ") + t;
}

}  // namespace

float checkedFloat(const JsonValue& v, double x, const char* expected) {
    const float f = float(x);
    if (!std::isfinite(f))
        v.fail(v.brief() + " is too large for the float it is used as (at most ±3.4e38); expected " + expected);
    if (x != 0 && !(std::abs(f) >= FLT_MIN))  // flushed to 0 or a denormal
        v.fail(v.brief() + " is too close to 0 for the float it is used as (use 0, or a magnitude of at least 1.2e-38); expected " +
               expected);
    return f;
}

namespace {
// checkedFloat for a value of parameter p; the message, only when needed, says what p allows.
float checkedFloat(const JsonValue& v, double x, const Param& p) {
    const float f = float(x);
    if (std::isfinite(f) && (x == 0 || std::abs(f) >= FLT_MIN)) return f;
    return checkedFloat(v, x, expected(p).c_str());
}
}  // namespace

Params::Params(const JsonValue& value, std::initializer_list<const TypeSpec*> tables, std::vector<std::string> excluded)
    : object_(value), excluded_(std::move(excluded)) {
    CHECK_LE(tables.size(), kMaxTables);
    for (const TypeSpec* t : tables) tableList_[tableCount_++] = t;
    const size_t n = value.memberCount();
    const Param** rows = inlineRows_;
    if (n > kInlineMembers) {
        moreRows_.resize(n);
        rows = moreRows_.data();
    }
    for (size_t i = 0; i < n; ++i) {
        rows[i] = tableRow(value.keyAt(i));
        unknownKey_ = unknownKey_ || !rows[i];
    }
    rows_ = rows;
}

const Param* Params::tableRow(std::string_view key) const {
    for (const std::string& e : excluded_)
        if (e == key) return nullptr;
    for (const TypeSpec* const* t = tablesBegin(); t != tablesEnd(); ++t)
        if (const Param* p = (*t)->find(key)) return p;
    return nullptr;
}

const Param& Params::row(std::string_view key) const {
    size_t member;
    return row(key, member);
}

const Param& Params::row(std::string_view key, size_t& member) const {
    // A key the object has was looked up when it was constructed: its row is the one the tables
    // give (for an excluded key none, and the tables below fail). Most reads end here, after a
    // scan of the object's few members instead of every table, and the member found is the
    // value read: no second scan for it.
    for (size_t i = 0, n = self().memberCount(); i < n; ++i)
        if (const Param* p = rows_[i]; p && sameKey(p->key, key)) {
            member = i;
            return *p;
        }
    member = kNoMember;
    // A key a parser reads but its tables do not list would be undocumented: a bug, not input.
    const bool applies = excluded_.empty() || std::find(excluded_.begin(), excluded_.end(), key) == excluded_.end();
    for (const TypeSpec* const* t = tablesBegin(); t != tablesEnd(); ++t)
        if (const Param* p = (*t)->find(key)) {
            CHECK(applies);
            return *p;
        }
    checkFailed(__FILE__, __LINE__, "the key \"" + std::string(key) + "\" is read but in no parameter table");
}

std::optional<JsonValue> Params::value(std::string_view key) {
    size_t member;
    const Param& p = row(key, member);
    return value(p, member);
}

std::optional<JsonValue> Params::value(const Param& p, size_t member) {
    std::optional<JsonValue> v;
    if (member != kNoMember) v = self().memberAt(member);
    if (v && v->isNull()) v.reset();
    if (!v && p.isRequired) {
        // A typo of the key is likelier than leaving it out: blame a key the tables do not know
        // (not a known one that happens to be close, such as "edge_u" for a missing "edge_v").
        for (size_t i = 0, n = self().memberCount(); i < n; ++i) {
            const std::string key(self().keyAt(i));
            if (!rows_[i] && !didYouMean(key, {p.key}).empty())
                self().memberAt(i).fail("unknown key \"" + excerpt(key) + "\"" + didYouMean(key, {p.key}) + " (\"" + p.key +
                                        "\" is required here)");
        }
        self().fail("missing required key \"" + p.key + "\"");
    }
    return v;
}

bool Params::has(std::string_view key) { return value(key).has_value(); }

float Params::number(const JsonValue& v, const Param& p) {
    if (!v.isNumber()) v.fail("expected " + expected(p) + ", got " + v.brief());
    const double x = v.number();
    if (!p.range.contains(x)) v.fail("expected " + expected(p) + ", got " + v.brief());
    return checkedFloat(v, x, p);
}

long long Params::integer(const JsonValue& v, const Param& p) {
    long long n;
    double x = 0;
    if (v.isNumber()) x = v.number();
    if (!v.isNumber() || (!v.integer(n) && x != std::floor(x)) || !p.range.contains(x))
        v.fail("expected " + expected(p) + ", got " + v.brief());
    if (!v.integer(n)) n = (long long)x;  // 4.0 or 1e3: whole, and within the range checked above
    return n;
}

Vec3 Params::vector(const JsonValue& v) {
    if (!v.isArray() || v.size() != 3) v.fail("expected [x, y, z], an array of 3 numbers, got " + v.brief());
    Vec3 out;
    for (size_t i = 0; i < 3; ++i) out[i] = checkedFloat(v.at(i), v.at(i).number(), "a finite float");
    return out;
}

Color Params::color(const JsonValue& v, const Param& p) {
    Color c;
    if (v.isNumber()) {
        c = Color(checkedFloat(v, v.number(), p));
    } else {
        if (!v.isArray() || v.size() != 3)
            v.fail("expected a colour ([r, g, b] or one number), channels" + p.range.describe(false) + ", got " + v.brief());
        c = {checkedFloat(v.at(0), v.at(0).number(), p), checkedFloat(v.at(1), v.at(1).number(), p),
             checkedFloat(v.at(2), v.at(2).number(), p)};
    }
    for (int k = 0; k < 3; ++k)
        if (!p.range.contains(c[k])) v.fail("colour channels must be" + p.range.describe(false) + ", got " + v.brief());
    return c;
}

float Params::number(std::string_view key) {
    size_t member;
    const Param& p = row(key, member);
    CHECK(p.kind == ParamKind::Number);
    const std::optional<JsonValue> v = value(p, member);
    if (!v) {
        CHECK(p.hasDefault);
        return float(p.defaultNumber);
    }
    return number(*v, p);
}

long long Params::integer(std::string_view key) {
    size_t member;
    const Param& p = row(key, member);
    CHECK(p.kind == ParamKind::Integer);
    const std::optional<JsonValue> v = value(p, member);
    if (!v) {
        CHECK(p.hasDefault);
        return (long long)p.defaultNumber;
    }
    return integer(*v, p);
}

uint64_t Params::unsignedInteger(std::string_view key) {
    size_t member;
    const Param& p = row(key, member);
    CHECK(p.kind == ParamKind::Integer);
    const std::optional<JsonValue> v = value(p, member);
    if (!v) {
        CHECK(p.hasDefault);
        return uint64_t(p.defaultNumber);
    }
    uint64_t n;
    if (!v->unsignedInteger(n)) v->fail("expected " + expected(p) + ", got " + v->brief());
    return n;
}

bool Params::boolean(std::string_view key) {
    size_t member;
    const Param& p = row(key, member);
    CHECK(p.kind == ParamKind::Boolean);
    const std::optional<JsonValue> v = value(p, member);
    if (!v) {
        CHECK(p.hasDefault);
        return p.defaultFlag;
    }
    return v->boolean();
}

std::string Params::string(std::string_view key) {
    size_t member;
    const Param& p = row(key, member);
    CHECK(p.kind == ParamKind::String);
    const std::optional<JsonValue> v = value(p, member);
    if (!v) {
        CHECK(p.hasDefault);
        return p.defaultText;
    }
    return v->string();
}

std::string Params::choice(std::string_view key) {
    size_t member;
    const Param& p = row(key, member);
    CHECK(p.kind == ParamKind::Choice);
    const std::optional<JsonValue> v = value(p, member);
    if (!v) {
        CHECK(p.hasDefault);
        return p.defaultText;
    }
    const std::string s = v->string();
    if (std::find(p.choices.begin(), p.choices.end(), s) == p.choices.end())
        v->fail("unknown value \"" + excerpt(s) + "\"" + didYouMean(s, p.choices) + "; allowed: " + p.typeDescription());
    return s;
}

Vec3 Params::vector(std::string_view key) {
    size_t member;
    const Param& p = row(key, member);
    CHECK(p.kind == ParamKind::Vector);
    const std::optional<JsonValue> v = value(p, member);
    if (!v) {
        CHECK(p.hasDefault);
        return p.defaultVector;
    }
    return vector(*v);
}

Color Params::color(std::string_view key) {
    size_t member;
    const Param& p = row(key, member);
    CHECK(p.kind == ParamKind::Color);
    const std::optional<JsonValue> v = value(p, member);
    if (!v) {
        CHECK(p.hasDefault);
        return Color(p.defaultVector.x, p.defaultVector.y, p.defaultVector.z);
    }
    return color(*v, p);
}

void Params::finish() const {
    if (!unknownKey_) return;
    // Only now, for the message, the list of what is allowed here.
    std::vector<std::string> allowed;
    for (const TypeSpec* const* t = tablesBegin(); t != tablesEnd(); ++t)
        for (const Param& p : (*t)->params)
            if (std::find(excluded_.begin(), excluded_.end(), p.key) == excluded_.end()) allowed.push_back(p.key);
    object_.finish(allowed);
}

}  // namespace penumbra
