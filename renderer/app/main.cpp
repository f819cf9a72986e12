// penumbra SCENE... — renders each scene file in turn; a scene that fails is reported and the
// others still render. Exit status: 0 when every scene rendered, 1 otherwise (usage errors too);
// after SIGINT or SIGTERM 128 + the signal (130, 143), the scenes after the interrupted one left
// unrendered. `penumbra merge FILES... -o OUT.exr` puts tiles and spp parts together
// (app/merge_command.h); `penumbra bench` runs the benchmark (app/bench.h).
#include <fmt/core.h>

#include <cstdio>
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
        fmt::print("{}\n", text);
        return;
    }
    std::ofstream out(options.statsFile);
    out << text << "\n";
    if (!out) throw Error(options.statsFile + ": cannot write the stats file");
}

}  // namespace

int main(int argc, char** argv) {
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
    for (const std::string& scene : options.scenes) {
        if (interruptRequested()) break;
        try {
            JobStats job = options.check ? checkSceneFile(scene, options) : renderSceneFile(scene, options);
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
