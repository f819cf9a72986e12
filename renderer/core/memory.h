// Process memory figures for the closing summary.
#pragma once

#include <cstddef>

namespace penumbra {

// Peak resident set size of this process so far, in bytes (getrusage ru_maxrss).
size_t peakResidentBytes();

}  // namespace penumbra
