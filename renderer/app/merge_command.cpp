#include "app/merge_command.h"

#include <fmt/core.h>

#include <chrono>
#include <cstdio>

#include "core/error.h"
#include "core/parallel.h"
#include "image/exr_merge.h"

namespace penumbra {

int mergeCommand(const Options& options) {
    const auto start = std::chrono::steady_clock::now();
    try {
        const int threads = options.threads > 0 ? options.threads : hardwareThreads();
        const MergeReport r = mergeExrFiles(options.mergeInputs, options.outfile, threads);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!options.quiet)
            fmt::print(stderr, "penumbra merge: {} files ({} spp part{}) → {}: {}x{}, pixels [{},{})x[{},{}), {} channels, {:.3f} s\n",
                       r.files, r.sppParts, r.sppParts == 1 ? "" : "s", options.outfile, r.fullWidth, r.fullHeight,
                       r.window.x0, r.window.x1, r.window.y0, r.window.y1, r.channels, seconds);
        return 0;
    } catch (const Error& e) {
        fmt::print(stderr, "penumbra merge: error: {}\n", e.what());
    } catch (const std::exception& e) {
        fmt::print(stderr, "penumbra merge: internal error: {}\n", e.what());
    }
    return 1;
}

}  // namespace penumbra
