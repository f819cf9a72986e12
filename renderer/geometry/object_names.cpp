#include "geometry/object_names.h"

#include <algorithm>

#include "core/check.h"
#include "core/error.h"

namespace penumbra {

uint32_t ObjectNames::add(std::string name, uint64_t count, Naming naming, uint64_t number, const ObjectNames* inner) {
    const uint32_t first = grow(count);
    if (count > 0) blocks_.push_back({first, uint32_t(count), std::move(name), naming, number, inner});
    return first;
}

uint32_t ObjectNames::grow(uint64_t count) {
    if (uint64_t(size_) + count >= kNone)
        throw Error("more than " + std::to_string(kNone - 1) + " objects in one scene (object indices are 32-bit)");
    const uint32_t first = size_;
    size_ += uint32_t(count);
    return first;
}

uint32_t ObjectNames::addNumbered(std::string_view base, uint64_t number, const ObjectNames* inner) {
    const uint64_t perElement = inner ? inner->size() : 1;
    Block* last = blocks_.empty() ? nullptr : &blocks_.back();
    // The name is compared last, as the dearest test.
    const bool joins = perElement > 0 && last && last->naming == Naming::Numbered && last->inner == inner &&
                       last->number + last->count / perElement == number && last->name == base;
    if (!joins) return add(std::string(base), perElement, Naming::Numbered, number, inner);
    const uint32_t first = grow(perElement);
    last->count += uint32_t(perElement);
    return first;
}

std::string ObjectNames::name(uint32_t object) const {
    DCHECK_LT(object, size_);
    const auto after = std::upper_bound(blocks_.begin(), blocks_.end(), object,
                                        [](uint32_t o, const Block& b) { return o < b.first; });
    const Block& b = *(after - 1);
    const uint32_t k = object - b.first;
    const uint32_t perElement = b.inner ? uint32_t(b.inner->size()) : 1;
    const uint64_t element = k / perElement;
    std::string name = b.naming == Naming::Rows       ? b.name + "[" + std::to_string(element) + "]"
                       : b.naming == Naming::Numbered ? b.name + "_" + std::to_string(b.number + element)
                                                      : b.name;
    if (b.inner) name += "/" + b.inner->name(k % perElement);
    return name;
}

std::vector<std::string> ObjectNames::all() const {
    std::vector<std::string> names;
    names.reserve(size_);
    for (uint32_t i = 0; i < size_; ++i) names.push_back(name(i));
    return names;
}

}  // namespace penumbra
