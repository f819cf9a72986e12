// Process memory figures: the closing summary's peak, and how much more this process can have
// (for the estimate a render checks before it allocates its film: app/memory_check.h).
#pragma once

#include <cstddef>
#include <string>

namespace penumbra {

// Peak resident set size of this process so far, in bytes (getrusage ru_maxrss).
size_t peakResidentBytes();

// The bytes this process can still allocate without being refused or killed, and what bounds
// it: the smallest of the kernel's estimate of available memory (MemAvailable, /proc/meminfo),
// the cgroup's memory.max less its memory.current (cgroup v2), and RLIMIT_AS less the address
// space in use. `bytes` is SIZE_MAX when none of them can be read.
struct MemoryHeadroom {
    size_t bytes;
    std::string limitedBy;  // e.g. "available memory (MemAvailable)"
};
MemoryHeadroom memoryHeadroom();

}  // namespace penumbra
