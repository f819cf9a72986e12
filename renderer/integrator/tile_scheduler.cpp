#include "integrator/tile_scheduler.h"

#include <algorithm>

#include "core/check.h"
#include "core/interrupt.h"

namespace penumbra {

size_t TileLog::doneCount() const {
    return size_t(std::count_if(tiles.begin(), tiles.end(), [](const TileRecord& t) { return t.done; }));
}

RayCounts TileLog::doneRays() const {
    RayCounts sum;
    for (const TileRecord& t : tiles)
        if (t.done) sum += t.rays;
    return sum;
}

double TileLog::imbalance() const {
    if (workers.empty()) return 1;
    double sum = 0, most = 0;
    for (const WorkerTotals& w : workers) {
        sum += w.busySeconds;
        most = std::max(most, w.busySeconds);
    }
    return sum > 0 ? most / (sum / double(workers.size())) : 1;
}

double TileLog::tailSeconds() const {
    if (workers.empty()) return 0;
    double firstIdle = seconds;
    for (const WorkerTotals& w : workers) firstIdle = std::min(firstIdle, w.lastEnd);
    return seconds - firstIdle;
}

WorkCounters TileLog::work() const {
    WorkCounters sum;
    for (const WorkerTotals& w : workers) sum += w.work;
    return sum;
}

std::string TileLog::doneRanges() const {
    std::string out;
    for (size_t i = 0; i < tiles.size();) {
        if (!tiles[i].done) {
            ++i;
            continue;
        }
        size_t j = i;
        while (j + 1 < tiles.size() && tiles[j + 1].done) ++j;
        out += (out.empty() ? "" : ",") + std::to_string(i) + (j > i ? "-" + std::to_string(j) : "");
        i = j + 1;
    }
    return out;
}

bool TileScheduler::abandoning() const {
    return interruptRequested() && secondsSinceInterrupt() >= options_.abandonAfter;
}

void TileScheduler::run(const std::vector<uint32_t>& order, const TileBody& body, TileLog& log) const {
    CHECK_EQ(log.tiles.size(), grid_.count());
    CHECK_EQ(order.size(), grid_.count());
    std::vector<uint32_t> pending;
    pending.reserve(order.size());
    for (uint32_t t : order)
        if (!log.tiles[t].done) pending.push_back(t);
    if (options_.observer) options_.observer->renderStarted(grid_.count(), grid_.count() - pending.size());

    log.workers.assign(size_t(parallelWorkers()), WorkerTotals());
    log.start = std::chrono::steady_clock::now();
    auto since = [&](std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double>(t - log.start).count();
    };
    parallelForWorkers(
        pending.size(),
        [&](size_t position, int worker) {
            if (interruptRequested()) return;  // hand out no more
            const uint32_t tile = pending[position];
            const WorkCounters before = tWorkCounters;
            TileRecord record;
            record.worker = worker;
            const auto start = std::chrono::steady_clock::now();
            record.done = body(tile, record.rays);
            const auto end = std::chrono::steady_clock::now();
            record.start = since(start);
            record.end = since(end);

            WorkerTotals& totals = log.workers[size_t(worker)];
            totals.busySeconds += record.end - record.start;
            totals.lastEnd = record.end;
            ++totals.tiles;
            totals.rays += record.rays;
            WorkCounters work = tWorkCounters;
            work -= before;
            totals.work += work;
            if (!record.done) record.rays = RayCounts();  // a resumed render traces them again
            log.tiles[tile] = record;
            if (record.done && options_.observer) options_.observer->tileFinished(tile, record);
        },
        options_.parallel);
    log.seconds = since(std::chrono::steady_clock::now());
    log.interruptSignal = interruptSignal();
    log.interrupted = log.interruptSignal != 0 && log.doneCount() < grid_.count();
}

}  // namespace penumbra
