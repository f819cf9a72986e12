// The two ways a PLY body is read, behind one interface that ply_reader.cpp's element loop is
// written against: BinaryPlyBody<swap> (little- or big-endian; `swap` when it is not the host's
// order) and AsciiPlyBody (one element per line, values separated by blanks). Every read is
// checked against the end of the file before it happens, so a truncated file or a count that
// lies is an Error, never a read past the end; an element's rows are checked to fit in what is
// left before any is read, so a huge count fails at once instead of reserving memory for it.
// Messages name the element and row: "name: face 7 (byte 1234): …" (binary: the row's offset in
// the file) and "name:line:column: face 7: …" (ASCII: where the value read last begins).
//
// The interface: room(element) (the size check), bytesLeft(), row(element, i) and endRow() around each row,
// value(type, what) (a scalar as double; `what` names the property for messages),
// integer(type, what) (an integer-typed scalar), list(countType, itemType, what) (a list's
// count, checked to fit), skip(property), finish() (nothing may follow the last element), fail(what).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "core/check.h"
#include "core/error.h"
#include "scene/mesh_text.h"
#include "scene/ply_header.h"

namespace penumbra {

template <bool kSwap>
class BinaryPlyBody {
  public:
    BinaryPlyBody(std::string_view bytes, size_t offset, const std::string& name)
        : begin_(reinterpret_cast<const unsigned char*>(bytes.data())), p_(begin_ + offset), end_(begin_ + bytes.size()), name_(name) {}

    void room(const PlyElement& element) {
        size_t rowBytes = 0;  // the least a row takes: its scalars and its lists' counts
        for (const PlyProperty& q : element.properties) rowBytes += sizeOf(q.isList ? q.countType : q.type);
        const size_t left = size_t(end_ - p_);
        if (rowBytes > 0 && element.count > left / rowBytes)
            throw Error(name_ + ": element \"" + excerpt(element.name, 40) + "\": " + std::to_string(element.count) +
                        " rows of at least " + std::to_string(rowBytes) + " bytes do not fit in the " + std::to_string(left) +
                        " bytes left at byte " + std::to_string(p_ - begin_) + " (the file is truncated, or the count is wrong)");
    }
    size_t bytesLeft() const { return size_t(end_ - p_); }
    void row(const PlyElement& element, uint64_t index) {
        element_ = &element;
        index_ = index;
        rowStart_ = p_;
    }
    void endRow() {}

    double value(PlyType type, const char* what) {
        need(sizeOf(type), what);
        switch (type) {
            case PlyType::Int8: return double(take<int8_t>());
            case PlyType::UInt8: return double(take<uint8_t>());
            case PlyType::Int16: return double(take<int16_t>());
            case PlyType::UInt16: return double(take<uint16_t>());
            case PlyType::Int32: return double(take<int32_t>());
            case PlyType::UInt32: return double(take<uint32_t>());
            case PlyType::Float32: return double(take<float>());
            case PlyType::Float64: return take<double>();
        }
        return 0;
    }
    int64_t integer(PlyType type, const char* what) {
        DCHECK(isInteger(type));
        need(sizeOf(type), what);
        switch (type) {
            case PlyType::Int8: return take<int8_t>();
            case PlyType::UInt8: return take<uint8_t>();
            case PlyType::Int16: return take<int16_t>();
            case PlyType::UInt16: return take<uint16_t>();
            case PlyType::Int32: return take<int32_t>();
            case PlyType::UInt32: return take<uint32_t>();
            default: return 0;
        }
    }

    int64_t list(PlyType countType, PlyType itemType, const char* what) {
        const int64_t n = integer(countType, what);
        if (n < 0) fail(std::string(what) + ": the list's count is " + std::to_string(n));
        if (uint64_t(n) > size_t(end_ - p_) / sizeOf(itemType))
            fail(std::string(what) + ": a list of " + std::to_string(n) + " " + nameOf(itemType) +
                 " runs past the end of the file (truncated, or a wrong count)");
        return n;
    }

    void skip(const PlyProperty& property) {
        const size_t n = property.isList ? size_t(list(property.countType, property.type, property.name.c_str())) : 1;
        need(n * sizeOf(property.type), property.name.c_str());
        p_ += n * sizeOf(property.type);
    }

    // The next `size` bytes, or null where fewer are left, and pass(size) past them: for the
    // bulk reads of ply_bulk.h, which check what they copy themselves.
    const unsigned char* next(size_t size) const { return size <= size_t(end_ - p_) ? p_ : nullptr; }
    void pass(size_t size) { p_ += size; }

    void finish() const {
        if (p_ != end_)
            throw Error(name_ + ": " + std::to_string(end_ - p_) + " bytes follow the last element at byte " +
                        std::to_string(p_ - begin_) + " (the header's counts are smaller than the data?)");
    }

    [[noreturn]] void fail(const std::string& what) const {
        throw Error(name_ + ": " + excerpt(element_->name, 40) + " " + std::to_string(index_) + " (byte " +
                    std::to_string(rowStart_ - begin_) + "): " + what);
    }

  private:
    void need(size_t bytes, const char* what) const {
        if (size_t(end_ - p_) < bytes) fail(std::string("the file ends inside ") + what + " (truncated, or a count is too large)");
    }

    template <typename T>
    T take() {
        unsigned char raw[sizeof(T)];
        std::memcpy(raw, p_, sizeof(T));
        if constexpr (kSwap)
            for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
        p_ += sizeof(T);
        T v;
        std::memcpy(&v, raw, sizeof(T));
        return v;
    }

    const unsigned char* begin_;
    const unsigned char* p_;
    const unsigned char* end_;
    const std::string& name_;
    const PlyElement* element_ = nullptr;
    uint64_t index_ = 0;
    const unsigned char* rowStart_ = nullptr;
};

class AsciiPlyBody {
  public:
    AsciiPlyBody(std::string_view text, size_t offset, const std::string& name)
        : text_(text), p_(text.data() + offset), end_(text.data() + text.size()), name_(name) {}

    // A row is a line of at least one character per value and a blank after each but the last.
    void room(const PlyElement& element);
    size_t bytesLeft() const { return size_t(end_ - p_); }
    void row(const PlyElement& element, uint64_t index);
    void endRow();

    double value(PlyType type, const char* what);
    int64_t integer(PlyType type, const char* what);
    int64_t list(PlyType countType, PlyType itemType, const char* what);
    void skip(const PlyProperty& property);
    void finish();

    // At the value read last (the row's start before any).
    [[noreturn]] void fail(const std::string& what) const { failAt(last_, what); }

  private:
    [[noreturn]] void failAt(const char* at, const std::string& what) const;
    // The next value's first byte on this row; fails naming `what` where the row has ended.
    const char* token(const char* what);

    std::string_view text_;
    const char* p_;
    const char* end_;
    const char* eol_ = nullptr;   // the end of the row being read
    const char* last_ = nullptr;  // the value read last
    const std::string& name_;
    const PlyElement* element_ = nullptr;
    uint64_t index_ = 0;
};

}  // namespace penumbra
