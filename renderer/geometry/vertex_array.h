// VertexArray: a mesh's vertex positions, float x y z (12 bytes each), as Embree reads them in
// place — held in a vector, or viewed where a mapped file lies (binary PLY rows of float x y z:
// read without a copy), the file kept mapped by the view for as long as the array lives.
// Embree reads a vertex with one 16-byte load, so the bytes after the last vertex must be
// readable: capacity() counts the Vec3 readable from data(); an owned array gets a spare one's
// room from padForEmbree(), a view is made only where its file goes on at least that far.
#pragma once

#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <memory>
#include <vector>

#include "math/vec3.h"

namespace penumbra {

class VertexArray {
  public:
    using value_type = Vec3;
    using const_iterator = const Vec3*;

    VertexArray() = default;
    VertexArray(std::vector<Vec3> owned) : owned_(std::move(owned)) {}  // implicit: a vector is one
    VertexArray(std::initializer_list<Vec3> list) : owned_(list) {}
    // `count` vertices at `data`, with `capacity` Vec3 readable there, which `keep` keeps alive.
    static VertexArray view(std::shared_ptr<const void> keep, const Vec3* data, size_t count, size_t capacity) {
        VertexArray a;
        a.keep_ = std::move(keep);
        a.view_ = data;
        a.count_ = count;
        a.capacity_ = capacity;
        return a;
    }

    bool isView() const { return view_ != nullptr; }
    size_t size() const { return view_ ? count_ : owned_.size(); }
    size_t capacity() const { return view_ ? capacity_ : owned_.capacity(); }
    const Vec3* data() const { return view_ ? view_ : owned_.data(); }
    const Vec3& operator[](size_t i) const { return data()[i]; }
    const_iterator begin() const { return data(); }
    const_iterator end() const { return data() + size(); }
    size_t bytes() const { return size() * sizeof(Vec3); }

    // Room for one Vec3 past the last (a view has it already).
    void padForEmbree() {
        if (!view_) owned_.reserve(owned_.size() + 1);
    }
    // The vertices as a vector to write into; a view is copied into one first (and released).
    std::vector<Vec3>& owned() {
        if (view_) {
            owned_.reserve(count_ + 1);
            owned_.assign(view_, view_ + count_);
            keep_.reset();
            view_ = nullptr;
            count_ = capacity_ = 0;
        }
        return owned_;
    }

    friend bool operator==(const VertexArray& a, const VertexArray& b) {
        return std::equal(a.begin(), a.end(), b.begin(), b.end());
    }

  private:
    std::vector<Vec3> owned_;
    std::shared_ptr<const void> keep_;  // what keeps a view's bytes mapped
    const Vec3* view_ = nullptr;
    size_t count_ = 0, capacity_ = 0;
};

}  // namespace penumbra
