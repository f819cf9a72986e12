#include "core/memory.h"

#include <sys/resource.h>

namespace penumbra {

size_t peakResidentBytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return size_t(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

}  // namespace penumbra
