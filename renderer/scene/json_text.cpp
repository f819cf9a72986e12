// The scene file's text made ready for the in-situ read (json_text.h). The three passes run
// chunk by chunk, split among the workers the thread limit allows: a chunk is read from memory
// once and then from the cache, and the page faults of the copy and of the mapped file are shared
// out, where one thread spent a fifth of the load of cones-L on them before the parse began
// (perf). A chunk ends just before an ASCII byte, which no multi-byte sequence contains, so each
// chunk's check finds what one pass over the whole text would.
#include "scene/json_text.h"

#include <algorithm>
#include <cstring>
#include <system_error>
#include <thread>
#include <vector>

#include "core/error.h"
#include "core/parallel.h"
#include "core/utf8.h"
#include "scene/json_reader.h"

namespace penumbra {

std::string filePosition(const std::string& file, std::string_view text, size_t offset) {
    return excerpt(file, 100) + ":" + lineAndColumn(text, offset);
}

std::unique_ptr<char[]> checkedInsituCopy(std::string_view text, const std::string& file) {
    constexpr size_t kChunk = size_t(1) << 18;  // within a core's L2
    constexpr size_t npos = std::string_view::npos;
    std::unique_ptr<char[]> insitu(new char[text.size() + kInsituPadding]);
    std::memset(insitu.get() + text.size(), 0, kInsituPadding);
    auto chunkBegin = [&](size_t c) {
        size_t i = std::min(c * kChunk, text.size());
        if (c > 0)
            while (i < text.size() && static_cast<unsigned char>(text[i]) >= 0x80) ++i;
        return i;
    };
    const size_t chunks = (text.size() + kChunk - 1) / kChunk;
    std::vector<size_t> nul(chunks, npos), invalid(chunks, npos);
    auto check = [&](size_t c) {
        const size_t begin = chunkBegin(c);
        const std::string_view part = text.substr(begin, chunkBegin(c + 1) - begin);
        if (const void* p = std::memchr(part.data(), 0, part.size()))
            nul[c] = begin + size_t(static_cast<const char*>(p) - part.data());
        if (const size_t bad = firstInvalidUtf8(part); bad != npos) invalid[c] = begin + bad;
        std::memcpy(insitu.get() + begin, part.data(), part.size());
    };
    // One run of chunks per worker, on threads of our own (joined, so ThreadSanitizer sees the
    // copy complete before the parse reads it; TBB's hand-over it cannot see).
    const size_t workers = std::min(chunks, size_t(parallelWorkers()));
    auto checkRun = [&](size_t w) {
        for (size_t c = w * chunks / workers; c < (w + 1) * chunks / workers; ++c) check(c);
    };
    // A thread that cannot be started (a process limit) leaves its run to this one: unwinding
    // past the threads already started would end the process.
    std::vector<std::thread> threads;
    size_t started = 1;
    try {
        for (; started < workers; ++started) threads.emplace_back(checkRun, started);
    } catch (const std::system_error&) {
    }
    for (size_t w = started; w < workers; ++w) checkRun(w);
    if (workers > 0) checkRun(0);
    for (std::thread& t : threads) t.join();
    auto first = [](const std::vector<size_t>& found) {
        return found.empty() ? npos : *std::min_element(found.begin(), found.end());
    };
    if (const size_t at = first(nul); at != npos)
        throw SceneError(filePosition(file, text, at), "a NUL byte, which JSON text cannot contain (is this a scene file?)");
    if (const size_t at = first(invalid); at != npos)
        throw SceneError(filePosition(file, text, at), "not UTF-8 text (an invalid byte sequence here)");
    return insitu;
}

}  // namespace penumbra
