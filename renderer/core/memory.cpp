#include "core/memory.h"

#include <sys/resource.h>

#include <cstdint>
#include <fstream>
#include <string>

namespace penumbra {

namespace {

// The number on the line of `file` that starts with `key` ("MemAvailable:   123 kB" in
// /proc/meminfo, "VmSize: …" in /proc/self/status), in bytes.
bool readKeyedBytes(const char* file, const std::string& key, size_t& bytes) {
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) {
        if (line.compare(0, key.size(), key) != 0) continue;
        try {
            bytes = size_t(std::stoull(line.substr(key.size()))) * (line.find("kB") != std::string::npos ? 1024 : 1);
        } catch (const std::exception&) {
            return false;
        }
        return true;
    }
    return false;
}

// A file holding one number (or "max").
bool readNumber(const char* file, size_t& value) {
    std::ifstream in(file);
    unsigned long long v = 0;
    if (!(in >> v)) return false;
    value = size_t(v);
    return true;
}

}  // namespace

size_t peakResidentBytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return size_t(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

MemoryHeadroom memoryHeadroom() {
    MemoryHeadroom h{SIZE_MAX, "nothing known"};
    auto bound = [&](size_t bytes, const char* what) {
        if (bytes < h.bytes) h = {bytes, what};
    };
    size_t available = 0;
    if (readKeyedBytes("/proc/meminfo", "MemAvailable:", available)) bound(available, "available memory (MemAvailable)");
    size_t cgroupMax = 0, cgroupCurrent = 0;
    if (readNumber("/sys/fs/cgroup/memory.max", cgroupMax) && readNumber("/sys/fs/cgroup/memory.current", cgroupCurrent))
        bound(cgroupMax > cgroupCurrent ? cgroupMax - cgroupCurrent : 0, "the cgroup's memory.max");
    rlimit as{};
    size_t addressSpace = 0;
    if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY &&
        readKeyedBytes("/proc/self/status", "VmSize:", addressSpace))
        bound(size_t(as.rlim_cur) > addressSpace ? size_t(as.rlim_cur) - addressSpace : 0, "the address-space limit (ulimit -v)");
    return h;
}

}  // namespace penumbra
