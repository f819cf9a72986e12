#include "core/check.h"

#include <cstdio>
#include <cstdlib>

namespace penumbra {

void checkFailed(const char* file, int line, const std::string& what) {
    std::fprintf(stderr, "penumbra: internal error (a bug, please report it): %s:%d: %s\n", file, line, what.c_str());
    std::fflush(stderr);
    std::abort();
}

}  // namespace penumbra
