// Options: everything the command line says, parsed once (app/cli.cpp) and then read-only.
// Flag names follow pbrt-v4. Scene-changing flags (--spp, --resolution, ...) become
// "key.path=value" overrides applied to each scene file before validation, after --set.
#pragma once

#include <string>
#include <vector>

namespace penumbra {

struct Options {
    std::vector<std::string> scenes;
    std::vector<std::string> overrides;  // key.path=value, in order of application
    std::string outfile;                 // -o: only with a single scene
    std::string ocioConfig;              // --ocio; empty: $OCIO, else the built-in config
    int threads = 0;                     // 0: all hardware threads
    bool quiet = false;
    bool check = false;                  // --check: load and check each scene, render nothing
    bool stats = false;                  // --stats: write the stats JSON
    std::string statsFile;               // "-" or empty: stdout
    bool describeRequested = false;      // --describe [TYPE]: print the format's tables, render nothing
    std::string describe;                // its TYPE; empty: the list of types
    bool describeMarkdown = false;       // --describe-markdown
    bool merge = false;                  // penumbra merge FILES... -o OUT: put tiles and spp parts together
    std::vector<std::string> mergeInputs;
    std::string traceFile;               // --trace: Chrome trace-event JSON of the whole run
    bool pinThreads = false;             // --pin-threads: worker w on the w-th allowed CPU
    std::string embreeConfig;            // --embree-config: passed to rtcNewDevice
    bool resume = false;                 // --resume: continue from the checkpoint beside the output
    bool bench = false;                  // `penumbra bench`: the benchmark (app/bench.h), scenes optional
    int benchRepeats = 3;                // timed renders per scene
    int benchWarmup = 1;                 // untimed renders first
    std::string benchJson;               // --json FILE ("-": stdout)
};

// Returns the parsed options; exits the process with status 0 after --help or --version, and
// with status 1 and one "penumbra: error: …" line for bad usage.
Options parseCommandLine(int argc, char** argv);

}  // namespace penumbra
