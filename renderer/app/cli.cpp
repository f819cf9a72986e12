#include <CLI/CLI.hpp>

#include <cstdlib>
#include <string>

#include "app/options.h"
#include "core/version.h"

namespace penumbra {

namespace {

// "x0,x1,y0,y1" → "[x0,x1,y0,y1]" for a JSON override, or a usage error.
std::string fourNumbers(const std::string& flag, const std::string& text) {
    int commas = 0;
    for (char c : text) commas += c == ',';
    if (commas != 3) throw CLI::ValidationError(flag, "expected four comma-separated numbers x0,x1,y0,y1");
    return "[" + text + "]";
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
    std::string pixelBounds, cropWindow, resolution, preview;
    int spp = 0;
    long long seed = -1;
    app.add_option("scenes", o.scenes, "Scene files to render, one after another");
    app.add_option("--describe", o.describe,
                   "Print the scene format's keys: the list of types, or one TYPE's table (e.g. cone, render), "
                   "aovs, stats")
        ->expected(0, 1);
    app.add_flag("--describe-markdown", o.describeMarkdown, "Print every table as Markdown (tools/scene_docs.py)")->group("");
    app.add_option("-o,--outfile", o.outfile, "Output EXR (only with a single scene; default: output.path)");
    app.add_option("--spp", spp, "Camera samples per pixel (render.spp)")->check(CLI::PositiveNumber);
    app.add_option("-t,--nthreads", o.threads, "Worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
    app.add_option("--seed", seed, "Random seed (render.seed)")->check(CLI::NonNegativeNumber);
    app.add_option("--pixelbounds", pixelBounds, "Render only pixels x0,x1,y0,y1 (half-open, full-image coordinates)");
    app.add_option("--cropwindow", cropWindow, "Render only the NDC window x0,x1,y0,y1 in [0,1]");
    app.add_option("--resolution", resolution, "Film size WxH (film.width, film.height)");
    app.add_option("--preview", preview, "Write a display-referred PNG/JPEG preview through OpenColorIO");
    app.add_option("--aovs", aovs, "AOVs to write: depth, normal, albedo, samples, spp, error")->delimiter(',');
    app.add_option("--set", sets, "Override a scene key: key.path=value (value is JSON or a string)");
    app.add_option("--ocio", o.ocioConfig, "OpenColorIO config for previews (default: $OCIO, else built-in)");
    app.add_flag("--stats", o.stats, "Write statistics as JSON to stdout, or to FILE with --stats=FILE");
    app.add_option("--stats-file", o.statsFile)->group("");  // target of --stats=FILE
    app.add_flag("-q,--quiet", o.quiet, "No progress and no summary");
    app.add_flag("--check", o.check, "Load and check each scene (keys, meshes, bulk files) and render nothing");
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
            args.push_back("--stats-file=" + a.substr(8));
        } else {
            args.push_back(a);
        }
    }
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them reversed
    try {
        app.parse(reversed);
        o.describeRequested = app.count("--describe") > 0;
        o.bench = bench->parsed();
        if (o.scenes.empty() && !o.describeRequested && !o.describeMarkdown && !o.bench)
            throw CLI::RequiredError("scenes");
        if (o.resume && o.check) throw CLI::ValidationError("--resume", "renders; --check renders nothing");
        if (!o.outfile.empty() && o.scenes.size() > 1)
            throw CLI::ValidationError("-o", "names one output file; with several scenes each uses its output.path");
        o.overrides = sets;
        if (!resolution.empty()) {
            const size_t x = resolution.find('x');
            if (x == std::string::npos) throw CLI::ValidationError("--resolution", "expected WxH, e.g. 640x480");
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
        if (spp > 0) o.overrides.push_back("render.spp=" + std::to_string(spp));
        if (seed >= 0) o.overrides.push_back("render.seed=" + std::to_string(seed));
        if (!o.outfile.empty()) o.overrides.push_back("output.path=" + jsonString(o.outfile));
        if (!preview.empty()) o.overrides.push_back("output.preview=" + jsonString(preview));
        if (app.count("--aovs")) {
            std::string list;
            for (const std::string& a : aovs) list += (list.empty() ? "\"" : ",\"") + a + "\"";
            o.overrides.push_back("output.aovs=[" + list + "]");
        }
    } catch (const CLI::ParseError& e) {
        std::exit(app.exit(e));
    }
    return o;
}

}  // namespace penumbra
