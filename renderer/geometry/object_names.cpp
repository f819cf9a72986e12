#include "geometry/object_names.h"

#include <algorithm>

#include "core/check.h"
#include "core/error.h"

namespace penumbra {

uint32_t ObjectNames::add(std::string name, uint64_t count, bool rows, const ObjectNames* inner) {
    if (uint64_t(size_) + count >= kNone)
        throw Error("more than " + std::to_string(kNone - 1) + " objects in one scene (object indices are 32-bit)");
    const uint32_t first = size_;
    if (count > 0) blocks_.push_back({first, uint32_t(count), std::move(name), rows, inner});
    size_ += uint32_t(count);
    return first;
}
std::string ObjectNames::name(uint32_t object) const {
    DCHECK_LT(object, size_);
    const auto after = std::upper_bound(blocks_.begin(), blocks_.end(), object,
                                        [](uint32_t o, const Block& b) { return o < b.first; });
    const Block& b = *(after - 1);
    const uint32_t k = object - b.first;
    const uint32_t perRow = b.inner ? uint32_t(b.inner->size()) : 1;
    std::string name = b.rows ? b.name + "[" + std::to_string(k / perRow) + "]" : b.name;
    if (b.inner) name += "/" + b.inner->name(k % perRow);
    return name;
}

std::vector<std::string> ObjectNames::all() const {
    std::vector<std::string> names;
    names.reserve(size_);
    for (uint32_t i = 0; i < size_; ++i) names.push_back(name(i));
    return names;
}

}  // namespace penumbra
