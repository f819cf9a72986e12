#include "scene/npy_array.h"

#include <cstring>
#include <limits>

#include "core/check.h"
#include "core/error.h"

namespace penumbra {

namespace {

// The value of key 'name' in the header's Python dict literal, as text ("'<f4'", "False",
// "(1000, 3)"), or empty.
std::string dictValue(const std::string& header, const std::string& name) {
    const size_t key = header.find("'" + name + "'");
    if (key == std::string::npos) return {};
    size_t p = header.find(':', key);
    if (p == std::string::npos) return {};
    ++p;
    while (p < header.size() && header[p] == ' ') ++p;
    size_t end = p;
    if (p < header.size() && header[p] == '(') {
        end = header.find(')', p);
        return end == std::string::npos ? std::string() : header.substr(p, end - p + 1);
    }
    while (end < header.size() && header[end] != ',' && header[end] != '}') ++end;
    return header.substr(p, end - p);
}

template <typename T>
T load(const unsigned char* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

}  // namespace

NpyArray::NpyArray(const std::string& path) : path_(path), file_(path, "array file") {
    const std::string where = excerpt(path, 100);
    const unsigned char* d = file_.data();
    const size_t size = file_.size();
    if (size < 10 || std::memcmp(d, "\x93NUMPY", 6) != 0)
        throw Error(where + ": not a NumPy .npy file (it does not start with \\x93NUMPY)");
    const int major = d[6];
    if (major < 1 || major > 3) throw Error(where + ": .npy format version " + std::to_string(major) + " (1 to 3 are read)");
    const size_t lengthBytes = major == 1 ? 2 : 4;
    if (size < 8 + lengthBytes) throw Error(where + ": the file ends inside its header");
    const size_t headerLength = major == 1 ? size_t(d[8]) | size_t(d[9]) << 8
                                           : size_t(d[8]) | size_t(d[9]) << 8 | size_t(d[10]) << 16 | size_t(d[11]) << 24;
    const size_t dataOffset = 8 + lengthBytes + headerLength;
    if (dataOffset > size) throw Error(where + ": the file ends inside its header");
    const std::string header(reinterpret_cast<const char*>(d + 8 + lengthBytes), headerLength);

    const std::string descr = dictValue(header, "descr");
    if (descr.size() != 5 || (descr[0] != '\'' && descr[0] != '"'))
        throw Error(where + ": dtype " + excerpt(descr, 40) + " is not one column of plain numbers (a structured dtype?)");
    const char order = descr[1], code = descr[2];
    itemSize_ = size_t(descr[3] - '0');
    if (order == '>' && itemSize_ > 1) throw Error(where + ": big-endian data (dtype " + descr + "); save it little-endian");
    switch (code) {
        case 'f': kind_ = Kind::Float; break;
        case 'i': kind_ = Kind::Signed; break;
        case 'u': kind_ = Kind::Unsigned; break;
        case 'b': kind_ = Kind::Bool; break;
        default: throw Error(where + ": dtype " + descr + " is not a float, integer or boolean");
    }
    const bool sizeOk = kind_ == Kind::Float ? (itemSize_ == 4 || itemSize_ == 8)
                        : kind_ == Kind::Bool ? itemSize_ == 1
                                              : (itemSize_ == 1 || itemSize_ == 2 || itemSize_ == 4 || itemSize_ == 8);
    if (!sizeOk) throw Error(where + ": dtype " + descr + " has an item size this reader does not take");
    if (dictValue(header, "fortran_order") != "False")
        throw Error(where + ": the array is in Fortran order; save it in C order (numpy.ascontiguousarray)");

    const std::string shape = dictValue(header, "shape");
    if (shape.size() < 2 || shape.front() != '(') throw Error(where + ": no shape in the header");
    size_t elements = 1;
    for (size_t p = 1; p < shape.size();) {
        while (p < shape.size() && (shape[p] == ' ' || shape[p] == ',')) ++p;
        if (p >= shape.size() || shape[p] == ')') break;
        size_t n = 0;
        for (; p < shape.size() && shape[p] >= '0' && shape[p] <= '9'; ++p) {
            if (n > std::numeric_limits<size_t>::max() / 10) throw Error(where + ": a dimension of the shape overflows");
            n = n * 10 + size_t(shape[p] - '0');
        }
        shape_.push_back(n);
        if (n != 0 && elements > std::numeric_limits<size_t>::max() / n) throw Error(where + ": the shape overflows");
        elements *= n;
        if (p < shape.size() && shape[p] != ',' && shape[p] != ')' && shape[p] != ' ')
            throw Error(where + ": cannot read the shape " + excerpt(shape, 40));
    }
    if (shape_.size() > 2) throw Error(where + ": " + std::to_string(shape_.size()) + " dimensions (1 or 2 are read)");
    // The byte count too: a shape whose elements fit a size_t but whose bytes wrap to the file's
    // size would promise data the file does not hold.
    if (elements > std::numeric_limits<size_t>::max() / itemSize_) throw Error(where + ": the shape overflows");
    const size_t bytes = elements * itemSize_;
    if (size - dataOffset != bytes)
        throw Error(where + ": the header promises " + std::to_string(bytes) + " bytes of data (" + describe() +
                    "), the file holds " + std::to_string(size - dataOffset) + (size - dataOffset < bytes ? " (truncated?)" : ""));
    data_ = d + dataOffset;
}

std::string NpyArray::describe() const {
    const char* name = kind_ == Kind::Float ? "float" : kind_ == Kind::Signed ? "int" : kind_ == Kind::Unsigned ? "uint" : "bool";
    std::string s = std::string(name) + (kind_ == Kind::Bool ? "" : std::to_string(itemSize_ * 8)) + " array of shape (";
    for (size_t i = 0; i < shape_.size(); ++i) s += (i ? ", " : "") + std::to_string(shape_[i]);
    return s + (shape_.size() == 1 ? ",)" : ")");
}

double NpyArray::at(size_t row, size_t column) const {
    const unsigned char* p = data_ + (row * columns() + column) * itemSize_;
    if (kind_ == Kind::Float) return itemSize_ == 4 ? double(load<float>(p)) : load<double>(p);
    if (kind_ == Kind::Signed) {
        switch (itemSize_) {
            case 1: return double(load<int8_t>(p));
            case 2: return double(load<int16_t>(p));
            case 4: return double(load<int32_t>(p));
            default: return double(load<int64_t>(p));
        }
    }
    return double(integerAt(row, column));
}

uint64_t NpyArray::integerAt(size_t row, size_t column) const {
    CHECK(kind_ != Kind::Float);
    const unsigned char* p = data_ + (row * columns() + column) * itemSize_;
    switch (itemSize_) {
        case 1: return kind_ == Kind::Signed ? uint64_t(int64_t(load<int8_t>(p))) : load<uint8_t>(p);
        case 2: return kind_ == Kind::Signed ? uint64_t(int64_t(load<int16_t>(p))) : load<uint16_t>(p);
        case 4: return kind_ == Kind::Signed ? uint64_t(int64_t(load<int32_t>(p))) : load<uint32_t>(p);
        default: return load<uint64_t>(p);
    }
}

}  // namespace penumbra
