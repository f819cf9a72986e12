// ObjectRuns: the object index (geometry/object_names.h) of each primitive of one geometry set,
// as runs of consecutive primitives whose objects advance by a constant step: a bulk set's rows
// are consecutive objects (10⁶ rows: one run), an instance set's instances step by their
// prototype's object count, and separately given objects of one kind that alternate regularly
// with other kinds (cone, sphere, cone, sphere, …) step by the period. A run of one primitive
// takes the next one whatever its step, so no run is shorter than two but the last: at most 6
// bytes a primitive, against 4 for a plain array, and next to nothing in the usual cases.
// Looked up only by the AOVs that name objects (object_id, crypto_object), in O(log runs): a
// render without them never touches it.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/check.h"

namespace penumbra {

class ObjectRuns {
  public:
    // The object of the next primitive; objects never decrease.
    void push(uint32_t object) {
        if (!runs_.empty() && count_ - runs_.back().firstPrim == 1 && object >= last_)
            runs_.back().step = object - last_;
        else if (runs_.empty() || object != last_ + runs_.back().step)
            runs_.push_back({count_, object, 0});
        last_ = object;
        ++count_;
    }
    uint32_t at(uint32_t prim) const {
        DCHECK_LT(prim, count_);
        const auto after =
            std::upper_bound(runs_.begin(), runs_.end(), prim, [](uint32_t p, const Run& r) { return p < r.firstPrim; });
        const Run& run = *(after - 1);
        return run.firstObject + (prim - run.firstPrim) * run.step;
    }
    size_t bytes() const { return runs_.size() * sizeof(Run); }

  private:
    struct Run {
        uint32_t firstPrim, firstObject, step;
    };
    uint32_t count_ = 0;
    uint32_t last_ = 0;
    std::vector<Run> runs_;
};

}  // namespace penumbra
