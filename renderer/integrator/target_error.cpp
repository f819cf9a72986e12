#include "integrator/target_error.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace penumbra {

namespace {

// The pilot: two samples per half. One per half is the fewest that give an estimate, but its
// relMSE estimate is biased low where a pixel's samples are heavy-tailed (the mean in the metric's
// denominator grows with the samples' spread): 0.39× the true relMSE on the glass and mirror scene
// of tests/render/target_error_test.cpp at 2 spp.
constexpr int kPilotSpp = 4;
// relMSE ∝ spp^−α after the pilot, until two rounds measure α: the steepest fall of the ladders
// of tools/reports/target_error.md (1 → 2 spp per half; the slope flattens as spp grows), so that
// the first prediction falls short of the target rather than past it: a short round costs one
// more pass over the tiles, a long one samples.
constexpr double kPilotRate = 2.0;
// α measured from two rounds (a secant: at least the local slope, which falls with spp) is clamped
// to the ladders' range, as estimates at a few spp are noisy.
constexpr double kMinRate = 0.4, kMaxRate = 2.0;
// A round grows the spp by at most this factor, so one bad estimate cannot overshoot far.
constexpr double kMaxGrowth = 16;

// Samples per pixel to reach `target` from the last round's (spp, estimate) along spp^−rate: even
// (two halves), more than `spp`, at most `maxSpp`.
int nextSpp(int spp, double estimate, double target, double rate, int maxSpp) {
    const double wanted = spp * std::min(kMaxGrowth, std::pow(estimate / target, 1.0 / rate));
    const int even = 2 * int(std::ceil(wanted / 2));
    return std::min(maxSpp, std::max(spp + 2, even));
}

// A round's tiles added to the render's record so far: the rays of each tile, and each worker's
// time, tiles and rays; tiles are done as the last round left them.
void addRound(TileLog& total, const TileLog& round) {
    if (total.workers.size() < round.workers.size()) total.workers.resize(round.workers.size());
    for (size_t w = 0; w < round.workers.size(); ++w) {
        WorkerTotals& t = total.workers[w];
        const WorkerTotals& r = round.workers[w];
        t.busySeconds += r.busySeconds;
        t.lastEnd = total.seconds + r.lastEnd;
        t.tiles += r.tiles;
        t.rays += r.rays;
        t.work += r.work;
    }
    for (size_t i = 0; i < round.tiles.size(); ++i) {
        const RayCounts rays = total.tiles[i].rays;
        total.tiles[i] = round.tiles[i];
        total.tiles[i].rays += rays;
    }
    total.seconds += round.seconds;
    total.interrupted = round.interrupted;
    total.interruptSignal = round.interruptSignal;
}

}  // namespace

RenderStats renderToTarget(const RenderScene& scene, const Accel& accel, const PerspectiveCamera& camera,
                           const RenderSettings& settings, Film& film, const RenderOptions& options) {
    CHECK(settings.targetError > 0);
    CHECK(options.resume == nullptr);
    const PixelBounds& window = film.dataWindow();
    const int maxSpp = std::max(kPilotSpp, settings.spp - settings.spp % 2);
    SampleHalves halves;
    halves.sums.assign(2 * size_t(window.width()) * size_t(window.height()), Color());
    RenderOptions round = options;
    round.halves = &halves;

    RenderStats stats;
    stats.log = TileLog(tileGridOf(film, settings).count());
    stats.log.start = std::chrono::steady_clock::now();
    for (int spp = std::min(kPilotSpp, maxSpp);;) {
        halves.begin = halves.end;
        halves.end = spp;
        const RenderStats done = renderImage(scene, accel, camera, settings, film, round);
        stats.rays += done.rays;
        stats.seconds += done.seconds;
        addRound(stats.log, done.log);
        if (done.log.interrupted) break;
        const double estimate = halves.estimatedRelMse();
        stats.rounds.push_back({spp, estimate});
        if (estimate <= settings.targetError || spp >= maxSpp) break;
        double rate = kPilotRate;
        if (stats.rounds.size() >= 2) {
            const TargetRound& before = stats.rounds[stats.rounds.size() - 2];
            if (before.estimatedRelMse > 0 && estimate > 0)
                rate = std::clamp(std::log(before.estimatedRelMse / estimate) / std::log(double(spp) / before.spp),
                                  kMinRate, kMaxRate);
        }
        spp = nextSpp(spp, estimate, settings.targetError, rate, maxSpp);
    }
    // An interrupted round leaves its tiles not done with the samples of the rounds before.
    stats.samplesPerPixel = stats.log.interrupted ? halves.begin : halves.end;
    stats.sampleBegin = 0;
    stats.sampleEnd = stats.samplesPerPixel;
    stats.meanSamplesPerPixel = double(stats.log.doneRays().camera) /
                                double(std::max<size_t>(1, size_t(window.width()) * size_t(window.height())));
    return stats;
}

}  // namespace penumbra
