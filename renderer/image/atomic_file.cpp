// Temp-file-and-rename output; see atomic_file.h.
#include "image/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/error.h"

namespace fs = std::filesystem;

namespace penumbra {

namespace {

// "out.exr" -> "out.exr.tmp-<pid>-<n>.exr": the full name first, so a leftover (after a crash)
// says which file it belonged to. pid separates processes writing into the same folder; the
// counter separates threads and repeated writes of one process.
std::string tempPathFor(const fs::path& path) {
    static std::atomic<unsigned> counter{0};
    const std::string suffix = ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    return path.string() + suffix + path.extension().string();
}

void removeQuietly(const std::string& file) {
    std::error_code ignored;
    fs::remove(file, ignored);
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::function<void(std::ofstream& out)>& write) {
    const fs::path target(path);
    const std::string name = excerpt(path, 100);  // as messages quote it
    if (target.filename().empty()) throw Error(name + ": not a file name");
    const fs::path parent = target.parent_path();
    if (!parent.empty()) {
        std::error_code ec;
        fs::create_directories(parent, ec);
        if (ec) throw Error(name + ": cannot create folder " + excerpt(parent.string(), 100) + ": " + ec.message());
    }

    const std::string temp = tempPathFor(target);
    try {
        std::ofstream out(temp, std::ios::binary);
        if (!out) throw Error(name + ": cannot create a temporary file beside it: " + std::strerror(errno));
        write(out);
        // Closing flushes the last buffered bytes; a failure there is as fatal as one before.
        out.close();
        if (!out) throw Error(name + ": writing failed");
    } catch (const Error&) {
        removeQuietly(temp);
        throw;
    } catch (const std::exception& e) {
        removeQuietly(temp);
        throw Error(name + ": " + excerpt(e.what(), 200));
    }
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        removeQuietly(temp);
        throw Error(name + ": cannot move the finished file into place: " + reason);
    }
}

}  // namespace penumbra
