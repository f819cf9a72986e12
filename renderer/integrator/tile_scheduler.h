// TileScheduler: runs a render's tiles on the worker threads and keeps the record of it.
//  - Order: tiles start in the order given (integrator/tile_order.h), handed out as the
//    Partitioner says (core/parallel.h; only Queue follows an order exactly).
//  - Resume: tiles the TileLog already marks done (restored from a checkpoint with their
//    pixels) are skipped.
//  - Cancellation: once an interrupt is requested (core/interrupt.h) no tile starts; tiles
//    running finish, unless they are still running `abandonAfter` seconds later — then they
//    give up (the tile body polls abandoning() once per pixel row) and stay not done.
//  - Record: per tile (TileRecord: worker, start and end, rays, done) and per worker thread
//    (WorkerTotals: busy time, tiles, rays, the tracer's WorkCounters), from which the trace,
//    the per-thread stats, the cost of a resumed render and the checkpoint are all made after
//    the render. Each tile's record is written by the one task that ran it, each worker's totals
//    by that worker, on cache lines of their own: nothing is shared per ray or per pixel.
//  - Live: a TileObserver hears of each tile as it finishes (the progress bar, tests).
// Times are seconds on std::chrono::steady_clock since TileLog::start.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/parallel.h"
#include "core/stats.h"
#include "core/work_counters.h"
#include "integrator/tile_grid.h"

namespace penumbra {

struct TileRecord {
    int worker = -1;            // the worker thread that ran it; -1: not run by this render
    double start = 0, end = 0;  // seconds since TileLog::start
    RayCounts rays;             // of a done tile (a resumed tile keeps those of the render that did it)
    bool done = false;          // every pixel rendered and in the film
};

// One worker thread's totals, on a cache line of its own.
struct alignas(64) WorkerTotals {
    double busySeconds = 0;  // inside tiles
    double lastEnd = 0;      // when its last tile ended (0: it ran none)
    uint64_t tiles = 0;      // tiles it ran (abandoned ones included)
    RayCounts rays;          // rays it traced (abandoned tiles included)
    WorkCounters work;
};

struct TileLog {
    std::chrono::steady_clock::time_point start;
    double seconds = 0;                 // the render's wall time
    std::vector<TileRecord> tiles;      // by scanline number
    std::vector<WorkerTotals> workers;  // by worker
    bool interrupted = false;           // an interrupt request left tiles not done
    int interruptSignal = 0;            // its signal

    explicit TileLog(size_t tileCount = 0) : tiles(tileCount) {}
    size_t doneCount() const;
    RayCounts doneRays() const;  // over done tiles: the image's rays, resumed tiles included
    // Busy time of the busiest worker over the mean (1: perfect balance).
    double imbalance() const;
    // From the moment the first worker ran out of tiles to the end of the render.
    double tailSeconds() const;
    WorkCounters work() const;  // summed over workers
    // The done tiles' numbers as ranges: "0-511,514,520-530" (empty when none).
    std::string doneRanges() const;
};

// Hears of tiles as they finish, on the worker that ran them (so: thread-safe, and quick).
class TileObserver {
  public:
    virtual void renderStarted(size_t tileCount, size_t alreadyDone) {}
    virtual void tileFinished(size_t tile, const TileRecord& record) = 0;

  protected:
    ~TileObserver() = default;
};

struct ScheduleOptions {
    ParallelOptions parallel;
    double abandonAfter = 0.5;  // seconds after an interrupt request
    TileObserver* observer = nullptr;
};

class TileScheduler {
  public:
    // Renders tile `tile` (its pixels into the film), counting its rays; returns false when it
    // gave up (abandoning()).
    using TileBody = std::function<bool(size_t tile, RayCounts& rays)>;

    TileScheduler(const TileGrid& grid, const ScheduleOptions& options) : grid_(grid), options_(options) {}

    // Runs `body` for every tile of `order` that `log` does not mark done; fills `log`.
    void run(const std::vector<uint32_t>& order, const TileBody& body, TileLog& log) const;
    // For the body, once per pixel row: whether to give up now.
    bool abandoning() const;

  private:
    TileGrid grid_;
    ScheduleOptions options_;
};

}  // namespace penumbra
