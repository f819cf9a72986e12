// The fields of the --stats JSON, each with its unit and meaning, and how it is read from a
// JobStats: the one list behind statsJson(), `penumbra --describe stats` and the --stats table in
// the README (generated, checked by a test). Paths are dotted ("seconds.render"): consecutive
// fields with the same prefix are written as one nested object, in this order.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "app/render_job.h"
#include "core/json_writer.h"

namespace penumbra {

struct StatsField {
    const char* path;
    const char* unit;
    const char* meaning;
    std::function<void(JsonWriter&, const JobStats&)> write;
};

const std::vector<StatsField>& statsFields();

}  // namespace penumbra
