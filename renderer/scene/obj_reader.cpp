#include "scene/obj_reader.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <unordered_map>
#include <vector>

#include "core/error.h"
#include "scene/mesh_text.h"
#include "scene/polygon_triangles.h"

namespace penumbra {

namespace {

constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
// Vertices are numbered in 32 bits (Embree's indices), kNone kept apart.
constexpr size_t kMaxCount = kNone - 1;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }  // a blank within a line

// Statements of the format that carry nothing a triangle mesh keeps (names, groups, smoothing,
// materials, texture coordinates, free-form parameters, lines, points, display attributes).
bool isIgnored(std::string_view keyword) {
    static constexpr std::string_view kIgnored[] = {"o", "g", "s", "usemtl", "mtllib", "vp", "l", "p", "mg", "lod",
                                                    "maplib", "usemap", "bevel", "c_interp", "d_interp",
                                                    "shadow_obj", "trace_obj"};
    return std::find(std::begin(kIgnored), std::end(kIgnored), keyword) != std::end(kIgnored);
}

// Output positions (or normals) in vertex order from the file's and each vertex's index into
// them; the file's own array when every vertex is its entry of the same number.
std::vector<Vec3> gather(std::vector<Vec3>& fromFile, const std::vector<uint32_t>& indexOf) {
    bool identity = indexOf.size() == fromFile.size();
    for (size_t i = 0; identity && i < indexOf.size(); ++i) identity = indexOf[i] == i;
    if (identity) return std::move(fromFile);
    std::vector<Vec3> out(indexOf.size());
    for (size_t i = 0; i < indexOf.size(); ++i) out[i] = fromFile[indexOf[i]];
    return out;
}

class ObjParser {
  public:
    ObjParser(std::string_view text, const std::string& name) : text_(text), name_(name) {}

    TriangleMesh parse() {
        const char* p = text_.data();
        const char* const end = p + text_.size();
        while (p < end) {
            const char* eol = static_cast<const char*>(std::memchr(p, '\n', size_t(end - p)));
            if (!eol) eol = end;
            const char* s = skipSpaces(p, eol);
            if (s < eol && *s != '#') {
                const char* k = s;
                while (k < eol && !isSpace(*k)) ++k;
                const std::string_view keyword(s, size_t(k - s));
                if (keyword == "v")
                    readVertex(s, k, eol);
                else if (keyword == "f")
                    readFace(s, k, eol);
                else if (keyword == "vn")
                    readNormal(s, k, eol);
                else if (keyword == "vt")
                    ++texcoordCount_;
                else if (!isIgnored(keyword))
                    fail(s, "unknown statement \"" + excerpt(std::string(keyword), 40) +
                                "\" (read: v, vn, f; ignored: o, g, s, usemtl, mtllib, vt, vp, l, p, comments)");
            }
            p = eol < end ? eol + 1 : end;
        }
        return finish();
    }

  private:
    [[noreturn]] void fail(const char* at, const std::string& what) const {
        throw Error(name_ + ":" + textPosition(text_, at) + ": " + what);
    }

    static const char* skipSpaces(const char* p, const char* eol) {
        while (p < eol && isSpace(*p)) ++p;
        return p;
    }

    // The numbers after the keyword of statement `what` (at most `max`) into `values`; returns how many.
    size_t readNumbers(const char* what, const char* p, const char* eol, float* values, size_t max) {
        size_t n = 0;
        for (;;) {
            p = skipSpaces(p, eol);
            if (p == eol || *p == '#') return n;
            if (n == max) fail(p, std::string("more than ") + std::to_string(max) + " numbers in " + what);
            const char* token = p;
            const NumberProblem problem = readNumberToken(p, eol, values[n]);
            if (problem != NumberProblem::None) fail(token, numberMessage(problem, token, eol));
            ++n;
        }
    }

    void readVertex(const char* statement, const char* p, const char* eol) {
        float c[6];
        const size_t n = readNumbers("a vertex", p, eol, c, 6);
        if (n != 3 && n != 4 && n != 6)
            fail(statement, "a vertex has 3 coordinates, optionally followed by w or by a colour r g b; found " +
                                std::to_string(n) + " numbers");
        if (positions_.size() == kMaxCount) fail(statement, "more than 2^32 - 2 vertices");
        positions_.emplace_back(c[0], c[1], c[2]);
        firstVertexOf_.push_back(kNone);
    }

    void readNormal(const char* statement, const char* p, const char* eol) {
        float c[3];
        const size_t n = readNumbers("a normal", p, eol, c, 3);
        if (n != 3) fail(statement, "a normal has 3 coordinates; found " + std::to_string(n));
        const Vec3 normal(c[0], c[1], c[2]);
        // Shading normalises it in float: its squared length must be a normal float.
        if (!(lengthSquared(normal) >= std::numeric_limits<float>::min())) fail(statement, "the normal is zero (or too short to normalise)");
        if (normals_.size() == kMaxCount) fail(statement, "more than 2^32 - 2 normals");
        normals_.push_back(normal);
    }

    // One index of a corner: 1-based, or negative counting back from the last of the `count`
    // defined so far; as a 0-based index.
    uint32_t readIndex(const char*& p, const char* eol, size_t count, const char* what, const char* plural) {
        const char* start = p;
        const bool negative = p < eol && *p == '-';
        if (negative) ++p;
        const char* digits = p;
        uint64_t value = 0;
        for (; p < eol && static_cast<unsigned char>(*p - '0') < 10; ++p)
            if (value < (uint64_t(1) << 40)) value = value * 10 + uint64_t(*p - '0');  // past any count: out of range below
        if (p == digits) fail(start, std::string("expected a ") + what + " index, got " + quotedToken(start, eol));
        if (value == 0) fail(start, std::string(what) + " index 0: OBJ indices start at 1 (or count back from -1)");
        if (value > count)
            fail(start, std::string(what) + " index " + std::string(start, p) + " is out of range: " + std::to_string(count) + " " +
                            plural + (count == 1 ? " is" : " are") + " defined before this line");
        return uint32_t(negative ? count - value : value - 1);
    }

    void readFace(const char* statement, const char* p, const char* eol) {
        cornerPositions_.clear();
        cornerNormals_.clear();
        for (;;) {
            p = skipSpaces(p, eol);
            if (p == eol || *p == '#') break;
            const char* corner = p;
            const uint32_t position = readIndex(p, eol, positions_.size(), "vertex", "vertices");
            uint32_t normal = kNone;
            if (p < eol && *p == '/') {
                ++p;
                if (p == eol || *p != '/') readIndex(p, eol, texcoordCount_, "texture coordinate", "texture coordinates");
                if (p < eol && *p == '/') {
                    ++p;
                    normal = readIndex(p, eol, normals_.size(), "normal", "normals");
                }
            }
            if (p < eol && !isSpace(*p))
                fail(corner, "malformed face corner " + quotedToken(corner, eol) + " (its forms are v, v/vt, v//vn and v/vt/vn)");
            (normal == kNone ? cornerWithoutNormal_ : cornerWithNormal_) = true;
            cornerPositions_.push_back(position);
            cornerNormals_.push_back(normal);
        }
        const size_t n = cornerPositions_.size();
        if (n < 3) fail(statement, "a face needs at least 3 corners, found " + std::to_string(n));
        triangulatePolygon(
            n, [&](size_t k) { return positions_[cornerPositions_[k]]; },
            [&](size_t a, size_t b, size_t c) {
                for (const size_t k : {a, b, c}) indices_.push_back(vertexOf(cornerPositions_[k], cornerNormals_[k], statement));
            });
    }

    // The output vertex of a (position, normal) pair, made on first use.
    uint32_t vertexOf(uint32_t position, uint32_t normal, const char* statement) {
        uint32_t& first = firstVertexOf_[position];
        if (first == kNone) return first = newVertex(position, normal, statement);
        if (vertexNormal_[first] == normal) return first;
        const auto [it, inserted] = moreVertices_.try_emplace(uint64_t(position) << 32 | normal, 0);
        if (inserted) it->second = newVertex(position, normal, statement);
        return it->second;
    }

    uint32_t newVertex(uint32_t position, uint32_t normal, const char* statement) {
        if (vertexPosition_.size() == kMaxCount) fail(statement, "more than 2^32 - 2 distinct (position, normal) pairs");
        vertexPosition_.push_back(position);
        vertexNormal_.push_back(normal);
        return uint32_t(vertexPosition_.size() - 1);
    }

    TriangleMesh finish() {
        if (indices_.empty()) throw Error(name_ + ": the file has no faces (no \"f\" statement)");
        if (indices_.size() / 3 > kMaxCount) throw Error(name_ + ": more than 2^32 - 2 triangles");
        const bool withNormals = cornerWithNormal_ && !cornerWithoutNormal_;
        if (cornerWithNormal_ && cornerWithoutNormal_) {
            // Normals are dropped: one vertex per position, in order of first use.
            std::vector<uint32_t> vertexOfPosition(positions_.size(), kNone), positionOf;
            for (uint32_t& i : indices_) {
                uint32_t& v = vertexOfPosition[vertexPosition_[i]];
                if (v == kNone) {
                    v = uint32_t(positionOf.size());
                    positionOf.push_back(vertexPosition_[i]);
                }
                i = v;
            }
            vertexPosition_ = std::move(positionOf);
        }
        TriangleMesh mesh;
        mesh.positions = gather(positions_, vertexPosition_);
        if (withNormals) mesh.normals = gather(normals_, vertexNormal_);
        mesh.indices = std::move(indices_);
        return mesh;
    }

    std::string_view text_;
    const std::string& name_;
    std::vector<Vec3> positions_, normals_;  // as the file defines them
    size_t texcoordCount_ = 0;
    // Each output vertex's position and normal (kNone: the corner has none) in the file's arrays.
    std::vector<uint32_t> vertexPosition_, vertexNormal_;
    // The first vertex made from each position (kNone before its first use): the lookup of every
    // corner when each position comes with one normal (or none), as is usual; the pairs beyond
    // those are in moreVertices_, keyed by position << 32 | normal.
    std::vector<uint32_t> firstVertexOf_;
    std::unordered_map<uint64_t, uint32_t> moreVertices_;
    std::vector<uint32_t> indices_;
    std::vector<uint32_t> cornerPositions_, cornerNormals_;  // of the face being read
    bool cornerWithNormal_ = false, cornerWithoutNormal_ = false;
};

}  // namespace

TriangleMesh parseObj(std::string_view text, const std::string& name) { return ObjParser(text, name).parse(); }

}  // namespace penumbra
