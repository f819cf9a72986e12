// Reading input files (scenes, meshes, bulk arrays) so that no path a user can give blocks,
// floods memory or fails obscurely: only a regular file is read (a directory, a FIFO, a device
// or a socket is refused by name, without blocking — the file is opened non-blocking and checked
// after opening, so a swap between the check and the read cannot fool it), a symlink loop or a
// missing permission is said as such, and "-" is standard input. Errors are penumbra::Error
// naming the path (cut to a readable length) and what was wrong.
#pragma once

#include <cstddef>
#include <string>

namespace penumbra {

// The whole file as bytes. `what` names it in messages ("scene file", "mesh").
std::string readInputFile(const std::string& path, const char* what);

// A read-only view of a regular file's bytes, memory-mapped (for bulk data read in place).
class MappedFile {
  public:
    MappedFile(const std::string& path, const char* what);
    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    const unsigned char* data() const { return data_; }
    size_t size() const { return size_; }

  private:
    const unsigned char* data_ = nullptr;
    size_t size_ = 0;
};

}  // namespace penumbra
