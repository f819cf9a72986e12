// Fuzz target: bytes as a .npy file (scene/npy_array.h), through an anonymous in-memory file,
// since NpyArray maps what it reads. Any input must give an array whose every element can be
// read, or a penumbra::Error; reading past the mapping is what the sanitizers catch.
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <string>

#include "core/check.h"
#include "core/error.h"
#include "fuzz_target.h"
#include "scene/npy_array.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const int fd = memfd_create("fuzz.npy", MFD_CLOEXEC);
    CHECK_GE(fd, 0);
    for (size_t done = 0; done < size;) {
        const ssize_t n = write(fd, data + done, size - done);
        CHECK_GT(n, 0);
        done += size_t(n);
    }
    try {
        const penumbra::NpyArray a("/proc/self/fd/" + std::to_string(fd));
        // Every element of a small array, the first 64 rows and the last of a large one; an
        // unsigned element reads the same as a double and as an integer.
        const size_t rows = a.rows(), columns = a.columns();
        for (size_t r = 0; r < rows; r = r + 1 < 64 ? r + 1 : std::max(r + 1, rows - 1))
            for (size_t c = 0; c < columns; ++c) {
                const double v = a.at(r, c);
                if (a.kind() == penumbra::NpyArray::Kind::Unsigned) CHECK_EQ(v, double(a.integerAt(r, c)));
            }
    } catch (const penumbra::Error&) {
    }
    close(fd);
    return 0;
}
