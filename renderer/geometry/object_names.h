// ObjectNames: the names of the objects of a scene or of one prototype, by object index — what
// the object_id and crypto_object AOVs name (scenes/README.md, "Object names"). Objects are
// numbered in file order; the rows of a bulk set, and the objects an instance places, take
// consecutive numbers. Kept as blocks, not as one string each, so a set of 10⁶ rows costs one
// entry; names are made when asked for. A block is one object ("floor"), the rows of a set
// ("rocks[0]", "rocks[1]", …), or instances of a prototype, each naming every object of the
// prototype "<instance>/<object in the prototype>" ("tree_3/trunk"; the rows of an instance
// set "forest[12]/trunk"). A name given in a file has no '/', '[' or ']', so no two blocks'
// names can meet as long as the blocks' own names differ (the scene builder checks that).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace penumbra {

class ObjectNames {
  public:
    static constexpr uint32_t kNone = ~0u;  // no object: a light, or nothing hit

    // Each adds a block and returns the index of its first object.
    uint32_t addObject(std::string name) { return add(std::move(name), 1, false, nullptr); }
    uint32_t addRows(std::string name, size_t rows) { return add(std::move(name), rows, true, nullptr); }
    // `count` instances of a prototype whose objects are `inner`: one named `name` (rows false),
    // or rows named "<name>[r]".
    uint32_t addInstances(std::string name, size_t count, bool rows, const ObjectNames& inner) {
        return add(std::move(name), uint64_t(count) * inner.size(), rows, &inner);
    }

    size_t size() const { return size_; }
    std::string name(uint32_t object) const;
    std::vector<std::string> all() const;

  private:
    struct Block {
        uint32_t first;
        uint32_t count;     // objects (rows × the prototype's objects for instances)
        std::string name;
        bool rows;          // row r is "<name>[r]"
        const ObjectNames* inner;  // instances: the prototype's objects
    };
    // Throws Error when the indices would pass 32 bits.
    uint32_t add(std::string name, uint64_t count, bool rows, const ObjectNames* inner);

    std::vector<Block> blocks_;
    uint32_t size_ = 0;
};

}  // namespace penumbra
