#include "scene/ply_header.h"

#include <charconv>
#include <cstring>

#include "core/error.h"
#include "scene/mesh_text.h"

namespace penumbra {

namespace {

struct TypeName {
    const char* name;
    PlyType type;
};
constexpr TypeName kTypeNames[] = {
    {"char", PlyType::Int8},       {"uchar", PlyType::UInt8},    {"short", PlyType::Int16},   {"ushort", PlyType::UInt16},
    {"int", PlyType::Int32},       {"uint", PlyType::UInt32},    {"float", PlyType::Float32}, {"double", PlyType::Float64},
    {"int8", PlyType::Int8},       {"uint8", PlyType::UInt8},    {"int16", PlyType::Int16},   {"uint16", PlyType::UInt16},
    {"int32", PlyType::Int32},     {"uint32", PlyType::UInt32},  {"float32", PlyType::Float32},
    {"float64", PlyType::Float64},
};

// A header line split into its words (blank-separated; a CR before the LF is a blank).
struct Line {
    const char* start;
    std::vector<std::string_view> words;
};

[[noreturn]] void headerError(std::string_view bytes, const std::string& name, const char* at, const std::string& what) {
    throw Error(name + ":" + textPosition(bytes, at) + ": " + what);
}

}  // namespace

size_t sizeOf(PlyType type) {
    switch (type) {
        case PlyType::Int8: case PlyType::UInt8: return 1;
        case PlyType::Int16: case PlyType::UInt16: return 2;
        case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
        case PlyType::Float64: return 8;
    }
    return 0;
}

bool isInteger(PlyType type) { return type != PlyType::Float32 && type != PlyType::Float64; }

const char* nameOf(PlyType type) {
    for (const TypeName& t : kTypeNames)
        if (t.type == type) return t.name;
    return "?";
}

PlyHeader parsePlyHeader(std::string_view bytes, const std::string& name) {
    const char* const begin = bytes.data();
    const char* const end = begin + bytes.size();
    auto fail = [&](const char* at, const std::string& what) { headerError(bytes, name, at, what); };
    if (!(bytes.substr(0, 4) == "ply\n" || bytes.substr(0, 5) == "ply\r\n"))
        fail(begin, "not a PLY file (it does not start with a line \"ply\")");

    auto typeNamed = [&](std::string_view word, const char* at) {
        for (const TypeName& t : kTypeNames)
            if (word == t.name) return t.type;
        headerError(bytes, name, at, "unknown property type \"" + excerpt(std::string(word), 40) +
                                     "\" (types: char uchar short ushort int uint float double, or int8 … float64)");
    };

    PlyHeader header;
    bool formatSeen = false;
    const char* p = static_cast<const char*>(std::memchr(begin, '\n', bytes.size())) + 1;
    for (;;) {
        if (p >= end) fail(end, "the file ends inside the header (no \"end_header\" line)");
        const char* eol = static_cast<const char*>(std::memchr(p, '\n', size_t(end - p)));
        if (!eol) fail(end, "the file ends inside the header (no \"end_header\" line)");
        Line line{p, {}};
        for (const char* q = p; q < eol;) {
            while (q < eol && isBlank(*q)) ++q;
            const char* w = q;
            q = tokenEnd(q, eol);
            if (q > w) line.words.emplace_back(w, size_t(q - w));
        }
        p = eol + 1;
        if (line.words.empty()) continue;
        const std::string_view keyword = line.words[0];
        const size_t n = line.words.size();
        if (keyword == "comment" || keyword == "obj_info") continue;
        if (keyword == "end_header") {
            if (!formatSeen) fail(line.start, "no \"format\" line before \"end_header\"");
            header.bodyOffset = size_t(p - begin);
            return header;
        }
        if (keyword == "format") {
            if (formatSeen) fail(line.start, "a second \"format\" line");
            if (n != 3) fail(line.start, "expected \"format ascii|binary_little_endian|binary_big_endian 1.0\"");
            if (line.words[1] == "ascii")
                header.format = PlyFormat::Ascii;
            else if (line.words[1] == "binary_little_endian")
                header.format = PlyFormat::BinaryLittleEndian;
            else if (line.words[1] == "binary_big_endian")
                header.format = PlyFormat::BinaryBigEndian;
            else
                fail(line.words[1].data(), "unknown format \"" + excerpt(std::string(line.words[1]), 40) +
                                               "\" (formats: ascii, binary_little_endian, binary_big_endian)");
            if (line.words[2] != "1.0") fail(line.words[2].data(), "PLY version " + excerpt(std::string(line.words[2]), 20) + " (1.0 is read)");
            formatSeen = true;
        } else if (keyword == "element") {
            if (!formatSeen) fail(line.start, "an element before the \"format\" line");
            if (n != 3) fail(line.start, "expected \"element NAME COUNT\"");
            PlyElement element{std::string(line.words[1]), 0, {}, line.start};
            const std::string_view count = line.words[2];
            const auto r = std::from_chars(count.data(), count.data() + count.size(), element.count);
            if (r.ec != std::errc() || r.ptr != count.data() + count.size())
                fail(count.data(), "the element count " + quotedToken(count.data(), eol) + " is not a non-negative integer");
            for (const PlyElement& e : header.elements)
                if (e.name == element.name) fail(line.words[1].data(), "a second element \"" + excerpt(element.name, 40) + "\"");
            header.elements.push_back(std::move(element));
        } else if (keyword == "property") {
            if (header.elements.empty()) fail(line.start, "a property before any element");
            PlyProperty property;
            property.at = line.start;
            if (n >= 2 && line.words[1] == "list") {
                if (n != 5) fail(line.start, "expected \"property list COUNT_TYPE ITEM_TYPE NAME\"");
                property.isList = true;
                property.countType = typeNamed(line.words[2], line.words[2].data());
                property.type = typeNamed(line.words[3], line.words[3].data());
                if (!isInteger(property.countType)) fail(line.words[2].data(), "a list's count type must be an integer type");
                property.name = std::string(line.words[4]);
            } else {
                if (n != 3) fail(line.start, "expected \"property TYPE NAME\" or \"property list COUNT_TYPE ITEM_TYPE NAME\"");
                property.type = typeNamed(line.words[1], line.words[1].data());
                property.name = std::string(line.words[2]);
            }
            PlyElement& element = header.elements.back();
            for (const PlyProperty& q : element.properties)
                if (q.name == property.name)
                    fail(line.start, "a second property \"" + excerpt(property.name, 40) + "\" in element \"" + excerpt(element.name, 40) + "\"");
            element.properties.push_back(std::move(property));
        } else {
            fail(line.start, "unknown header line \"" + excerpt(std::string(keyword), 40) +
                                 "\" (header lines: format, element, property, comment, obj_info, end_header)");
        }
    }
}

}  // namespace penumbra
