// The header of a PLY file (Greg Turk's polygon file format, as
// https://paulbourke.net/dataformats/ply/ describes it): "ply", "format ascii|binary_little_endian|
// binary_big_endian 1.0", then elements in file order, each "element NAME COUNT" followed by its
// properties, "property TYPE NAME" or "property list COUNT_TYPE ITEM_TYPE NAME", and "end_header".
// Lines end with LF or CR LF; "comment" and "obj_info" lines are skipped. Types are the spec's
// names (char uchar short ushort int uint float double) or their sized aliases (int8 … float64).
// This file reads the syntax only; what a mesh needs of it is ply_reader.cpp's business.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra {

enum class PlyFormat : uint8_t { Ascii, BinaryLittleEndian, BinaryBigEndian };
enum class PlyType : uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

size_t sizeOf(PlyType type);
bool isInteger(PlyType type);
const char* nameOf(PlyType type);

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::Float32;  // of the value, or of a list's items
    bool isList = false;
    PlyType countType = PlyType::UInt8;  // of a list's item count
    const char* at = nullptr;            // its header line, for messages
};

struct PlyElement {
    std::string name;
    uint64_t count = 0;
    std::vector<PlyProperty> properties;
    const char* at = nullptr;  // its header line, for messages
};

struct PlyHeader {
    PlyFormat format = PlyFormat::Ascii;
    std::vector<PlyElement> elements;
    size_t bodyOffset = 0;  // the first byte after "end_header" and its line end
};

// The header at the start of `bytes`; an Error "name:line:column: what" when it is malformed
// (not PLY, an unknown format, version or type, a property outside an element, a list whose
// count or items are not integers, a repeated element or property name, no end_header).
PlyHeader parsePlyHeader(std::string_view bytes, const std::string& name);

}  // namespace penumbra
