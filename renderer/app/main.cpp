// penumbra SCENE... — renders each scene file in turn; a scene that fails is reported and the
// others still render. Exit status: 0 when every scene rendered, 1 otherwise (usage errors too);
// after SIGINT or SIGTERM 128 + the signal (130, 143), the scenes after the interrupted one left
// unrendered. `penumbra merge FILES... -o OUT.exr` puts tiles and spp parts together
// (app/merge_command.h); `penumbra bench` runs the benchmark (app/bench.h).
#include <fmt/core.h>

#include <cstdio>
#include <system_error>
#include <fstream>

#include "app/bench.h"
#include "app/describe_command.h"
#include "app/merge_command.h"
#include "app/options.h"
#include "app/render_job.h"
#include "app/signals.h"
#include "app/summary.h"
#include "app/trace.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/parallel.h"
#include "image/atomic_file.h"

using namespace penumbra;

namespace {

void writeStats(const Options& options, const std::vector<std::string>& jsons) {
    std::string text = jsons.size() == 1 ? jsons[0] : "[\n";
    if (jsons.size() != 1) {
        for (size_t i = 0; i < jsons.size(); ++i) text += jsons[i] + (i + 1 < jsons.size() ? ",\n" : "\n");
        text += "]";
    }
    if (options.statsFile.empty() || options.statsFile == "-") {
        // Checked: a full or closed stdout must not lose the stats with status 0.
        if (std::fputs((text + "\n").c_str(), stdout) < 0 || std::fflush(stdout) != 0)
            throw Error("standard output: cannot write the stats");
        return;
    }
    writeFileAtomically(options.statsFile, [&](std::ofstream& out) { out << text << "\n"; });
}

int run(int argc, char** argv) {
    const InterruptHandlers handlers;  // first, before any thread exists
    const Options options = parseCommandLine(argc, argv);
    if (options.merge) return mergeCommand(options);
    if (options.describeMarkdown) return describeMarkdownCommand();
    if (options.describeRequested) return describeCommand(options.describe);
    const ThreadLimit threads(options.threads);
    if (options.bench) return benchCommand(options);
    int failures = 0;
    std::vector<std::string> stats;
    std::vector<JobStats> traced;
    std::vector<std::string> outputs;  // of the scenes so far: a later one may not replace them
    for (const std::string& scene : options.scenes) {
        if (interruptRequested()) break;
        try {
            JobStats job = options.check ? checkSceneFile(scene, options) : renderSceneFile(scene, options, &outputs);
            if (!options.quiet) (options.check ? printCheckSummary : printSummary)(job);
            stats.push_back(statsJson(job));
            if (!options.traceFile.empty()) traced.push_back(std::move(job));
        } catch (const Error& e) {
            fmt::print(stderr, "penumbra: error: {}\n", e.what());
            ++failures;
        } catch (const std::exception& e) {
            fmt::print(stderr, "penumbra: internal error while rendering {}: {}\n", scene, e.what());
            ++failures;
        }
    }
    try {
        if (options.stats) writeStats(options, stats);
        if (!options.traceFile.empty()) {
            const std::string trace = traceJson(traced);
            writeFileAtomically(options.traceFile, [&](std::ofstream& out) { out << trace << "\n"; });
        }
    } catch (const Error& e) {
        fmt::print(stderr, "penumbra: error: {}\n", e.what());
        ++failures;
    }
    if (failures > 0 && options.scenes.size() > 1)
        fmt::print(stderr, "penumbra: {} of {} scenes failed\n", failures, options.scenes.size());
    if (const int signal = interruptSignal()) {
        fmt::print(stderr, "penumbra: stopped by {}\n", signalName(signal));
        return 128 + signal;
    }
    return failures == 0 ? 0 : 1;
}

}  // namespace

// A stderr that cannot be written (a full disk, /dev/full) must not turn a message into a
// crash: fmt throws then, and the run ends with status 1 instead.
int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::system_error&) {
        return 1;
    }
}
