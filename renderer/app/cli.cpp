#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/options.h"
#include "app/output_check.h"
#include "core/error.h"
#include "core/version.h"
#include "image/aov.h"

namespace penumbra {

namespace {

// More threads than any machine this runs on has; a larger -t is a typo.
constexpr uint64_t kMaxThreads = 4096;

// A usage error: "FLAG: WHAT", the flag's text quoted at most a few dozen characters long.
[[noreturn]] void usage(const std::string& flag, const std::string& what) { throw CLI::ValidationError(flag, what); }

// "x0,x1,y0,y1" → "[x0,x1,y0,y1]" for a JSON override, or a usage error. Each part must be a
// number as JSON writes it, so nothing but four numbers reaches the override.
std::string fourNumbers(const std::string& flag, const std::string& text) {
    std::vector<std::string> parts{""};
    for (char c : text) {
        if (c == ',')
            parts.emplace_back();
        else
            parts.back().push_back(c);
    }
    bool numbers = parts.size() == 4;
    for (const std::string& p : parts) {
        double v;
        const auto [end, error] = std::from_chars(p.data(), p.data() + p.size(), v);
        numbers = numbers && !p.empty() && error == std::errc() && end == p.data() + p.size() && p[0] != '+';
    }
    if (!numbers) usage(flag, "expected four comma-separated numbers x0,x1,y0,y1, got \"" + excerpt(text, 40) + "\"");
    return "[" + text + "]";
}

// "i/N" → "[i,N]" for a JSON override, or a usage error; the scene's table checks the range.
std::string partOf(const std::string& flag, const std::string& text) {
    const size_t slash = text.find('/');
    auto digits = [](const std::string& s) { return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos; };
    if (slash == std::string::npos || !digits(text.substr(0, slash)) || !digits(text.substr(slash + 1)))
        usage(flag, "expected i/N, two whole numbers, e.g. 3/8, got \"" + excerpt(text, 40) + "\"");
    return "[" + text.substr(0, slash) + "," + text.substr(slash + 1) + "]";
}

// A whole number in decimal digits that fits a uint64 and lies in [lo, hi], or a usage error that
// says the range (the scene's own ranges are checked where the value lands, with the key path).
uint64_t wholeNumber(const std::string& flag, const std::string& text, uint64_t lo, uint64_t hi) {
    const std::string range = std::to_string(lo) + "…" + std::to_string(hi);
    uint64_t v = 0;
    const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (!digits || error != std::errc() || end != text.data() + text.size() || v < lo || v > hi)
        usage(flag, "expected a whole number " + range + ", got \"" + excerpt(text, 40) + "\"");
    return v;
}

// A JSON string literal, so a file name such as "123" is not read as a number.
std::string jsonString(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

}  // namespace

Options parseCommandLine(int argc, char** argv) {
    CLI::App app{"Penumbra: renders scene files (JSON, format v1) to scene-linear OpenEXR.", "penumbra"};
    app.set_version_flag("--version", std::string("Penumbra ") + kVersion);
    Options o;
    std::vector<std::string> sets, aovs;
    std::string pixelBounds, cropWindow, tile, sppSplit, resolution, preview, spp, seed, threads;
    app.add_option("scenes", o.scenes, "Scene files to render, one after another");
    app.add_option("--describe", o.describe,
                   "Print the scene format's keys: the list of types, or one TYPE's table (e.g. cone, render), "
                   "aovs, stats")
        ->expected(0, 1);
    app.add_flag("--describe-markdown", o.describeMarkdown, "Print every table as Markdown (tools/scene_docs.py)")->group("");
    app.add_option("-o,--outfile", o.outfile, "Output EXR (only with a single scene; default: output.path)");
    // Numbers as text, checked here: CLI11's own checks print ranges as 300-digit numbers and
    // saturate a seed above 2^63 without a word.
    app.add_option("--spp", spp, "Camera samples per pixel (render.spp)");
    app.add_option("-t,--nthreads", threads, "Worker threads (default: all cores)");
    app.add_option("--seed", seed, "Random seed, 0…2^64−1 (render.seed)");
    app.add_option("--pixelbounds", pixelBounds, "Render only pixels x0,x1,y0,y1 (half-open, full-image coordinates)");
    app.add_option("--cropwindow", cropWindow, "Render only the NDC window x0,x1,y0,y1 in [0,1]");
    app.add_option("--tile", tile, "Render only tile i of N: the window cut into N bands of rows (film.tile)");
    app.add_option("--spp-split", sppSplit, "Render only part k of K of each pixel's samples (render.spp_split)");
    app.add_option("--resolution", resolution, "Film size WxH (film.width, film.height)");
    app.add_option("--preview", preview, "Write a display-referred PNG/JPEG preview through OpenColorIO");
    std::string aovList;
    for (const std::string& name : aovNames()) aovList += (aovList.empty() ? "" : ", ") + name;
    app.add_option("--aovs", aovs, "AOVs to write: " + aovList)->delimiter(',');
    app.add_option("--set", sets, "Override a scene key: key.path=value (value is JSON or a string)");
    app.add_option("--ocio", o.ocioConfig, "OpenColorIO config for previews (default: $OCIO, else built-in)");
    app.add_flag("--stats", o.stats, "Write statistics as JSON to stdout, or to FILE with --stats=FILE");
    app.add_option("--stats-file", o.statsFile)->group("");  // target of --stats=FILE
    app.add_flag("-q,--quiet", o.quiet, "No progress and no summary");
    app.add_flag("--check", o.check, "Load and check each scene (keys, meshes, bulk files) and render nothing");
    CLI::App* merge = app.add_subcommand(
        "merge", "Put the EXRs of one image's tiles and spp parts together: penumbra merge FILES... -o OUT.exr");
    merge->add_option("files", o.mergeInputs, "EXRs that penumbra wrote with --tile, --spp-split or crops")->required();
    merge->add_option("-o,--outfile", o.outfile, "The merged EXR")->required();
    merge->add_flag("-q,--quiet", o.quiet, "No summary line");
    merge->add_option("-t,--nthreads", o.threads, "Threads reading and writing EXR (default: all cores)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--trace", o.traceFile, "Write a Chrome trace-event JSON of the run (Perfetto, chrome://tracing)");
    app.add_flag("--pin-threads", o.pinThreads, "Pin worker thread w to the w-th CPU this process may use");
    app.add_option("--embree-config", o.embreeConfig, "Embree device configuration, e.g. isa=avx2 (Embree's rtcNewDevice)");
    app.add_flag("--resume", o.resume,
                 "Continue an interrupted render from the checkpoint beside its output (OUT.exr.checkpoint)");

    CLI::App* bench = app.add_subcommand(
        "bench", "Benchmark: render the shipped benchmark scenes (or SCENE...) with warm-up and repeats, report "
                 "median and spread of samples/s and Mrays/s and the machine");
    bench->add_option("scenes", o.scenes, "Scenes to benchmark instead of the shipped ones");
    bench->add_option("--repeats", o.benchRepeats, "Timed renders per scene (default 3)")->check(CLI::PositiveNumber);
    bench->add_option("--warmup", o.benchWarmup, "Untimed renders per scene first (default 1)")->check(CLI::NonNegativeNumber);
    bench->add_option("--json", o.benchJson, "Write the results as JSON to FILE (- for stdout)");
    bench->fallthrough();  // -t, --spp, --resolution, --set, ... as for a render

    // `--stats=FILE` names a file; a bare `--stats` must not swallow the next scene path.
    std::vector<std::string> args;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a.rfind("--stats=", 0) == 0) {
            args.push_back("--stats");
            args.push_back("--stats-file");
            args.push_back(a.substr(8));
        } else if ((a == "-t" || a == "--nthreads" || a == "--spp" || a == "--seed") && i + 1 < argc) {
            // The value verbatim, even "-1": CLI11 would take it for a flag and report a count
            // of arguments instead of the bad number (which wholeNumber below names).
            args.push_back((a == "-t" ? "--nthreads" : a) + "=" + argv[++i]);
        } else {
            args.push_back(a);
        }
    }
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them reversed
    try {
        app.parse(reversed);
        o.describeRequested = app.count("--describe") > 0;
        o.merge = merge->parsed();
        if (o.merge) return o;
        o.bench = bench->parsed();
        if (o.scenes.empty() && !o.describeRequested && !o.describeMarkdown && !o.bench)
            throw CLI::RequiredError("scenes");
        if (o.resume && o.check) throw CLI::ValidationError("--resume", "renders; --check renders nothing");
        if (app.count("--outfile") && o.outfile.empty()) usage("-o", "needs a file name (an .exr)");
        if (app.count("--stats-file") && o.statsFile.empty())
            usage("--stats", "=FILE needs a file name (or give --stats alone for standard output)");
        // The run's own files (written at the end, even when scenes fail) checked against what
        // the command line names; each scene's outputs are checked when it is loaded.
        for (const auto& [flag, file] : {std::pair{"--stats", o.statsFile}, std::pair{"--trace", o.traceFile}}) {
            if (file.empty() || file == "-") continue;
            for (const std::string& other : {o.outfile, preview, o.traceFile == file ? std::string() : o.traceFile})
                if (!other.empty() && sameFile(file, other))
                    usage(flag, "\"" + excerpt(file, 60) + "\" is also another output of this run");
            for (const std::string& scene : o.scenes)
                if (sameFile(file, scene)) usage(flag, "\"" + excerpt(file, 60) + "\" is a scene file of this run");
        }
        if (!o.outfile.empty() && o.scenes.size() > 1)
            usage("-o", "names one output file; with several scenes each uses its output.path");
        if (app.count("--pixelbounds") && app.count("--cropwindow"))
            usage("--cropwindow", "and --pixelbounds both choose the pixels to render: give one of them");
        if (app.count("--nthreads")) o.threads = int(wholeNumber("-t/--nthreads", threads, 0, kMaxThreads));
        o.overrides = sets;
        if (!resolution.empty()) {
            const size_t x = resolution.find('x');
            if (x == std::string::npos) usage("--resolution", "expected WxH, e.g. 640x480, got \"" + excerpt(resolution, 40) + "\"");
            // Each side is checked against film.width/height's range where it lands.
            wholeNumber("--resolution width", resolution.substr(0, x), 0, UINT64_MAX);
            wholeNumber("--resolution height", resolution.substr(x + 1), 0, UINT64_MAX);
            o.overrides.push_back("film.width=" + resolution.substr(0, x));
            o.overrides.push_back("film.height=" + resolution.substr(x + 1));
        }
        if (!pixelBounds.empty()) {
            o.overrides.push_back("film.crop_window=null");
            o.overrides.push_back("film.pixel_bounds=" + fourNumbers("--pixelbounds", pixelBounds));
        }
        if (!cropWindow.empty()) {
            o.overrides.push_back("film.pixel_bounds=null");
            o.overrides.push_back("film.crop_window=" + fourNumbers("--cropwindow", cropWindow));
        }
        if (!tile.empty()) o.overrides.push_back("film.tile=" + partOf("--tile", tile));
        if (!sppSplit.empty()) o.overrides.push_back("render.spp_split=" + partOf("--spp-split", sppSplit));
        // render.spp's range is the scene table's, checked with the key path where it lands.
        if (app.count("--spp")) o.overrides.push_back("render.spp=" + std::to_string(wholeNumber("--spp", spp, 0, UINT64_MAX)));
        if (app.count("--seed")) o.overrides.push_back("render.seed=" + std::to_string(wholeNumber("--seed", seed, 0, UINT64_MAX)));
        if (!o.outfile.empty()) o.overrides.push_back("output.path=" + jsonString(o.outfile));
        if (!preview.empty()) o.overrides.push_back("output.preview=" + jsonString(preview));
        if (app.count("--aovs")) {
            std::string list;
            for (const std::string& a : aovs) list += (list.empty() ? "\"" : ",\"") + a + "\"";
            o.overrides.push_back("output.aovs=[" + list + "]");
        }
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) std::exit(app.exit(e));  // --help, --version
        // One line in the form of every other error, status 1 (CLI11's own codes run 101–120).
        std::fprintf(stderr, "penumbra: error: %s\nRun with --help for more information.\n", excerpt(e.what(), 300).c_str());
        std::exit(1);
    }
    return o;
}

}  // namespace penumbra
