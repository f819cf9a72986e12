// ObjectNames: the names of the objects of a scene or of one prototype, by object index — what
// the object_id and crypto_object AOVs name (scenes/README.md, "Object names"). Objects are
// numbered in file order; the rows of a bulk set, and the objects an instance places, take
// consecutive numbers. Kept as blocks, not as one string each, so a set of 10⁶ rows costs one
// entry; names are made when asked for. A block is one object ("floor"), the rows of a set
// ("rocks[0]", "rocks[1]", …), elements numbered on from a base ("cone_7", "cone_8", …: default
// names, so that 10⁶ cones written one by one are one block too), or instances of a prototype,
// each naming every object of the prototype "<instance>/<object in the prototype>"
// ("tree_3/trunk"; the rows of an instance set "forest[12]/trunk"). A name given in a file has
// no '/', '[' or ']', so no two blocks' names can meet as long as the blocks' own names differ
// (the scene builder checks that).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra {

class ObjectNames {
  public:
    static constexpr uint32_t kNone = ~0u;  // no object: a light, or nothing hit

    // Each adds objects and returns the index of the first.
    uint32_t addObject(std::string name) { return add(std::move(name), 1, Naming::One, 0, nullptr); }
    uint32_t addRows(std::string name, size_t rows) { return add(std::move(name), rows, Naming::Rows, 0, nullptr); }
    // `count` instances of a prototype whose objects are `inner`: one named `name` (rows false),
    // or rows named "<name>[r]".
    uint32_t addInstances(std::string name, size_t count, bool rows, const ObjectNames& inner) {
        return add(std::move(name), uint64_t(count) * inner.size(), rows ? Naming::Rows : Naming::One, 0, &inner);
    }
    // One object named "<base>_<number>", or (`inner` given) one instance of that name. It joins
    // the last block when that block numbers the same base, in the same way, up to number − 1.
    uint32_t addNumbered(std::string_view base, uint64_t number, const ObjectNames* inner = nullptr);

    size_t size() const { return size_; }
    std::string name(uint32_t object) const;
    std::vector<std::string> all() const;
    size_t blockCount() const { return blocks_.size(); }

  private:
    enum class Naming : uint8_t {
        One,       // one object (or instance): the name itself
        Rows,      // element r is "<name>[r]"
        Numbered,  // element j is "<name>_<number + j>"
    };
    struct Block {
        uint32_t first;
        uint32_t count;     // objects (elements × the prototype's objects for instances)
        std::string name;
        Naming naming;
        uint64_t number;    // Numbered: its first element's
        const ObjectNames* inner;  // instances: the prototype's objects
    };
    uint32_t add(std::string name, uint64_t count, Naming naming, uint64_t number, const ObjectNames* inner);
    // Takes `count` more indices and returns the first; throws Error when they would pass 32 bits.
    uint32_t grow(uint64_t count);

    std::vector<Block> blocks_;
    uint32_t size_ = 0;
};

}  // namespace penumbra
