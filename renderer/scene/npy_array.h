// NpyArray: a NumPy .npy file (format versions 1–3, https://numpy.org/doc/stable/reference/
// generated/numpy.lib.format.html) mapped read-only, for the bulk primitive sets of a scene file:
// one column of numbers per file, as `numpy.save` writes it. Accepted: C order, little-endian
// (or byte-sized) floats f4/f8, signed and unsigned integers of 1, 2, 4 and 8 bytes, booleans;
// one or two dimensions. The data stay in the page cache; values are read in place. Every
// problem — not a file, not .npy, a header that lies about the size, a dtype or shape the
// column does not take — is an Error naming the file and saying what was found and what is wanted.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/file.h"

namespace penumbra {

class NpyArray {
  public:
    enum class Kind : uint8_t { Float, Signed, Unsigned, Bool };

    explicit NpyArray(const std::string& path);

    const std::string& path() const { return path_; }
    Kind kind() const { return kind_; }
    size_t itemSize() const { return itemSize_; }
    const std::vector<size_t>& shape() const { return shape_; }
    size_t rows() const { return shape_.empty() ? 1 : shape_[0]; }
    size_t columns() const { return shape_.size() < 2 ? 1 : shape_[1]; }
    // "float32 array of shape (1000, 3)", for messages.
    std::string describe() const;

    // Element (row, column) as a double (integers exactly up to 2^53).
    double at(size_t row, size_t column = 0) const;
    // Element (row, column) of an integer or boolean array, exactly; CHECKed otherwise.
    uint64_t integerAt(size_t row, size_t column = 0) const;

  private:
    std::string path_;
    MappedFile file_;
    Kind kind_ = Kind::Float;
    size_t itemSize_ = 0;
    std::vector<size_t> shape_;
    const unsigned char* data_ = nullptr;
};

}  // namespace penumbra
