// Staged, checked, temp-file-and-rename output; see atomic_file.h.
#include "image/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/error.h"

namespace fs = std::filesystem;

namespace penumbra {

namespace {

void removeQuietly(const std::string& file) {
    std::error_code ignored;
    fs::remove(file, ignored);
}

// A new, empty temporary file in `folder`, named by pid and a counter (short, so any legal
// destination name works; unique across processes and threads), created exclusively with the
// permissions a plain new file gets (0666 less the umask).
std::string createTemp(const fs::path& folder, const std::string& name) {
    static std::atomic<unsigned> counter{0};
    for (int attempt = 0;; ++attempt) {
        const std::string temp = ((folder.empty() ? fs::path(".") : folder) /
                                  (".penumbra-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".tmp"))
                                     .string();
        const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            ::close(fd);
            return temp;
        }
        if (errno != EEXIST || attempt > 100)
            throw Error(name + ": cannot create a temporary file beside it: " + std::strerror(errno));
    }
}

// fsync of a closed file's data: the rename must not land before the bytes (a crash after the
// rename would otherwise leave an empty or short file under the final name).
void syncToDisk(const std::string& temp, const std::string& name) {
    const int fd = ::open(temp.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw Error(name + ": cannot reopen the written file: " + std::strerror(errno));
    const bool synced = ::fsync(fd) == 0;
    const int error = errno;
    if (::close(fd) != 0 || !synced) throw Error(name + ": writing failed (fsync: " + std::strerror(synced ? errno : error) + ")");
}

}  // namespace

OutputStage::~OutputStage() {
    for (const Staged& s : staged_) removeQuietly(s.temp);
}

void OutputStage::stage(const std::string& path, const std::function<void(std::ofstream& out)>& write) {
    const fs::path target(path);
    const std::string name = excerpt(path, 100);  // as messages quote it
    if (path.empty() || target.filename().empty()) throw Error(name + ": not a file name");
    const fs::path parent = target.parent_path();
    if (!parent.empty()) {
        std::error_code ec;
        fs::create_directories(parent, ec);
        if (ec) throw Error(name + ": cannot create folder " + excerpt(parent.string(), 100) + ": " + ec.message());
    }
    // Renaming onto a device, FIFO or socket would replace it (as root, even /dev/full); a
    // folder cannot be replaced. Only regular files (or nothing) are destinations.
    std::error_code ec;
    const fs::file_status status = fs::status(target, ec);
    if (fs::is_directory(status)) throw Error(name + ": is a folder, not a file");
    if (fs::exists(status) && !fs::is_regular_file(status))
        throw Error(name + ": not a regular file (a device, FIFO or socket); outputs are written as files");

    const std::string temp = createTemp(parent, name);
    try {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out) throw Error(name + ": cannot open a temporary file beside it: " + std::strerror(errno));
        write(out);
        out.flush();
        if (!out) throw Error(name + ": writing failed (" + std::strerror(errno) + ")");
        // Closing writes the last buffered bytes; a failure there is as fatal as one before.
        out.close();
        if (!out) throw Error(name + ": writing failed on close (" + std::strerror(errno) + ")");
        syncToDisk(temp, name);
    } catch (const Error&) {
        removeQuietly(temp);
        throw;
    } catch (const std::exception& e) {
        removeQuietly(temp);
        throw Error(name + ": " + excerpt(e.what(), 200));
    }
    staged_.push_back({path, temp});
}

void OutputStage::commit() {
    for (size_t i = 0; i < staged_.size(); ++i) {
        const Staged& s = staged_[i];
        if (std::rename(s.temp.c_str(), s.path.c_str()) != 0) {
            const std::string reason = std::strerror(errno);
            throw Error(excerpt(s.path, 100) + ": cannot move the finished file into place: " + reason +
                        (i > 0 ? " (" + excerpt(staged_[0].path, 100) + " was already replaced)" : ""));
        }
        // Committed: no longer ours to remove.
        staged_[i].temp.clear();
    }
    staged_.clear();
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ofstream& out)>& write,
                         OutputStage* stage) {
    if (stage) return stage->stage(path, write);
    OutputStage own;
    own.stage(path, write);
    own.commit();
}

}  // namespace penumbra
