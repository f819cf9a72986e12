#include "core/file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <iterator>
#include <new>

#include "core/error.h"

namespace penumbra {

namespace {

std::string kindOf(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

std::string reason(int error) {
    switch (error) {
        case ENOENT: return "no such file";
        case ELOOP: return "too many levels of symbolic links (a symlink loop?)";
        case EACCES: return "permission denied";
        case ENOTDIR: return "not a directory (a part of the path before the name is a file)";
        case ENAMETOOLONG: return "the path is too long";
        default: return std::strerror(error);
    }
}

// An open descriptor of a regular file, or an Error.
int openRegular(const std::string& path, const char* what, struct stat& info) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) throw Error(excerpt(path, 100) + ": cannot open the " + what + ": " + reason(errno));
    if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
        const std::string kind = kindOf(info.st_mode);
        ::close(fd);
        throw Error(excerpt(path, 100) + ": the " + what + " is " + kind + ", not a file");
    }
    return fd;
}

}  // namespace

std::string readInputFile(const std::string& path, const char* what) {
    if (path == "-") return std::string(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
    struct stat info {};
    const int fd = openRegular(path, what, info);
    std::string bytes;
    try {
        bytes.resize(size_t(info.st_size));
    } catch (const std::bad_alloc&) {
        ::close(fd);
        throw Error(excerpt(path, 100) + ": not enough memory to read the " + what + " (" +
                    std::to_string(info.st_size) + " bytes)");
    }
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::read(fd, &bytes[done], bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int error = n < 0 ? errno : 0;
            ::close(fd);
            throw Error(excerpt(path, 100) + ": cannot read the " + what + ": " +
                        (error ? reason(error) : "it shrank while being read"));
        }
        done += size_t(n);
    }
    ::close(fd);
    return bytes;
}

MappedFile::MappedFile(const std::string& path, const char* what) {
    struct stat info {};
    const int fd = openRegular(path, what, info);
    size_ = size_t(info.st_size);
    if (size_ > 0) {
        void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
        if (p == MAP_FAILED) {
            const int error = errno;
            ::close(fd);
            throw Error(excerpt(path, 100) + ": cannot map the " + what + ": " + reason(error));
        }
        data_ = static_cast<const unsigned char*>(p);
    }
    ::close(fd);
}

MappedFile::~MappedFile() {
    if (data_) ::munmap(const_cast<unsigned char*>(data_), size_);
}

}  // namespace penumbra
