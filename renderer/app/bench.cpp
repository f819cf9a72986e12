#include "app/bench.h"

#include <fmt/core.h>
#include <sys/utsname.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "accel/accel.h"
#include "app/bench_scenes.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/json_writer.h"
#include "core/parallel.h"
#include "core/version.h"
#include "image/atomic_file.h"
#include "integrator/renderer.h"
#include "scene/loader.h"

namespace penumbra {

namespace {

// Median, min and max of a series (each run's value).
struct Spread {
    std::vector<double> runs;
    double median() const {
        std::vector<double> v = runs;
        std::sort(v.begin(), v.end());
        const size_t n = v.size();
        return n == 0 ? 0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }
    double min() const { return runs.empty() ? 0 : *std::min_element(runs.begin(), runs.end()); }
    double max() const { return runs.empty() ? 0 : *std::max_element(runs.begin(), runs.end()); }
    void write(JsonWriter& w) const {
        w.beginObject().key("median").value(median()).key("min").value(min()).key("max").value(max()).key("runs").beginArray();
        for (double r : runs) w.value(r);
        w.endArray().endObject();
    }
};

struct SceneResult {
    std::string scene, kind;
    int width = 0, height = 0, spp = 0;
    uint64_t samples = 0, rays = 0;  // per render
    double loadSeconds = 0, buildSeconds = 0;
    Spread renderSeconds, samplesPerSecond, mraysPerSecond;
};

struct Machine {
    std::string cpu, os;
    int cpus = 0, threads = 0;
    EmbreeInfo embree;
};

std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown";
}

SceneResult benchScene(const std::string& file, const char* kind, const LoadedScene& loaded, const Options& options,
                       Machine& machine) {
    SceneResult r;
    r.scene = file;
    r.kind = kind;
    const Accel accel(loaded.scene.geometries, options.embreeConfig);
    machine.embree = accel.embreeInfo();
    r.buildSeconds = accel.buildSeconds();
    const PerspectiveCamera camera(loaded.camera, loaded.film.width, loaded.film.height);
    r.width = loaded.film.width;
    r.height = loaded.film.height;
    RenderOptions run;
    run.pinThreads = options.pinThreads;
    for (int i = 0; i < options.benchWarmup + options.benchRepeats && !interruptRequested(); ++i) {
        Film film(loaded.film.width, loaded.film.height, loaded.film.window, 0);
        const RenderStats stats = renderImage(loaded.scene, accel, camera, loaded.render, film, run);
        r.spp = stats.samplesPerPixel;
        r.samples = stats.rays.camera;
        r.rays = stats.rays.total();
        if (i < options.benchWarmup || stats.log.interrupted) continue;
        r.renderSeconds.runs.push_back(stats.seconds);
        r.samplesPerSecond.runs.push_back(double(stats.rays.camera) / stats.seconds);
        r.mraysPerSecond.runs.push_back(double(stats.rays.total()) / stats.seconds / 1e6);
    }
    return r;
}

std::string json(const Machine& m, const Options& options, const std::vector<SceneResult>& results) {
    JsonWriter w;
    w.beginObject().key("penumbra_version").value(kVersion);
    w.key("machine").beginObject().key("cpu").value(m.cpu).key("cpus").value(m.cpus).key("threads").value(m.threads);
    w.key("os").value(m.os).key("embree_version").value(m.embree.version).key("embree_isa").value(m.embree.isa);
    w.key("embree_config").value(m.embree.config).key("tbb_version").value(tbbVersion());
    w.key("pinned_threads").value(options.pinThreads).endObject();
    w.key("settings").beginObject().key("warmup").value(options.benchWarmup).key("repeats").value(options.benchRepeats);
    w.key("overrides").beginArray();
    for (const std::string& o : options.overrides) w.value(o);
    w.endArray().endObject();
    w.key("scenes").beginArray();
    for (const SceneResult& r : results) {
        w.beginObject().key("scene").value(r.scene).key("kind").value(r.kind);
        w.key("width").value(r.width).key("height").value(r.height).key("spp").value(r.spp);
        w.key("samples_per_render").value(r.samples).key("rays_per_render").value(r.rays);
        w.key("load_seconds").value(r.loadSeconds).key("build_seconds").value(r.buildSeconds);
        w.key("render_seconds");
        r.renderSeconds.write(w);
        w.key("samples_per_second");
        r.samplesPerSecond.write(w);
        w.key("mrays_per_second");
        r.mraysPerSecond.write(w);
        w.endObject();
    }
    w.endArray().endObject();
    return w.text();
}

}  // namespace

int benchCommand(const Options& options) {
    Machine machine;
    machine.cpu = cpuModel();
    machine.cpus = allowedCpus();
    machine.threads = parallelWorkers();
    utsname name{};
    if (uname(&name) == 0) machine.os = std::string(name.sysname) + " " + name.release + " " + name.machine;

    std::vector<SceneResult> results;
    try {
        auto run = [&](const std::string& file, const char* kind, const LoadedScene& loaded, double loadSeconds) {
            results.push_back(benchScene(file, kind, loaded, options, machine));
            results.back().loadSeconds = loadSeconds;
        };
        auto timed = [](auto load) {
            const auto start = std::chrono::steady_clock::now();
            LoadedScene loaded = load();
            return std::make_pair(std::move(loaded), std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        };
        if (options.scenes.empty()) {
            for (const BenchScene& s : benchScenes()) {
                if (interruptRequested()) break;
                auto [loaded, seconds] = timed([&] { return loadSceneFromText(s.text, s.file, ".", options.overrides); });
                run(s.file, s.kind, loaded, seconds);
            }
        } else {
            for (const std::string& file : options.scenes) {
                if (interruptRequested()) break;
                auto [loaded, seconds] = timed([&] { return loadScene(file, options.overrides); });
                run(file, "given", loaded, seconds);
            }
        }
    } catch (const Error& e) {
        fmt::print(stderr, "penumbra: bench: error: {}\n", e.what());
        return 1;
    }

    fmt::print(stderr, "Penumbra {} bench: {}, {} CPUs, {} threads, Embree {} {}; warm-up {}, {} timed runs\n", kVersion,
               machine.cpu, machine.cpus, machine.threads, machine.embree.version, machine.embree.isa,
               options.benchWarmup, options.benchRepeats);
    fmt::print(stderr, "  {:<22} {:>11} {:>27} {:>22}\n", "scene", "size", "samples/s (median, min-max)",
               "Mrays/s (median, min-max)");
    for (const SceneResult& r : results)
        fmt::print(stderr, "  {:<22} {:>11} {:>9.3g} ({:.3g}-{:.3g}) {:>9.2f} ({:.2f}-{:.2f})\n", r.scene,
                   fmt::format("{}x{}x{}", r.width, r.height, r.spp), r.samplesPerSecond.median(),
                   r.samplesPerSecond.min(), r.samplesPerSecond.max(), r.mraysPerSecond.median(),
                   r.mraysPerSecond.min(), r.mraysPerSecond.max());
    if (!options.benchJson.empty()) {
        const std::string text = json(machine, options, results);
        try {
            if (options.benchJson == "-")
                fmt::print("{}\n", text);
            else
                writeFileAtomically(options.benchJson, [&](std::ofstream& out) { out << text << "\n"; });
        } catch (const Error& e) {
            fmt::print(stderr, "penumbra: bench: error: {}\n", e.what());
            return 1;
        }
    }
    if (const int signal = interruptSignal()) return 128 + signal;
    return 0;
}

}  // namespace penumbra
