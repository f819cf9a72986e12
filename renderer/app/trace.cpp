#include "app/trace.h"

#include <algorithm>

#include "core/json_writer.h"
#include "core/version.h"

namespace penumbra {

namespace {

using Clock = std::chrono::steady_clock;

double micros(Clock::time_point t, Clock::time_point epoch) { return std::chrono::duration<double, std::micro>(t - epoch).count(); }

void event(JsonWriter& w, const char* phase, const std::string& name, const char* category, double ts, int tid) {
    w.beginObject().key("name").value(name).key("ph").value(phase);
    if (category) w.key("cat").value(category);
    w.key("ts").value(ts).key("pid").value(1).key("tid").value(tid);
}

void threadName(JsonWriter& w, int tid, const std::string& name) {
    w.beginObject().key("name").value("thread_name").key("ph").value("M").key("pid").value(1).key("tid").value(tid);
    w.key("args").beginObject().key("name").value(name).endObject().endObject();
}

void tileEvents(JsonWriter& w, const JobStats& job, double renderStart) {
    for (size_t t = 0; t < job.tiles.tiles.size(); ++t) {
        const TileRecord& r = job.tiles.tiles[t];
        if (r.worker < 0) continue;  // done by an earlier, interrupted run
        const PixelBounds b = job.grid.bounds(t);
        event(w, "X", "tile " + std::to_string(t), "tile", renderStart + r.start * 1e6, r.worker);
        w.key("dur").value((r.end - r.start) * 1e6);
        w.key("args").beginObject().key("tile").value(uint64_t(t));
        w.key("x0").value(b.x0).key("x1").value(b.x1).key("y0").value(b.y0).key("y1").value(b.y1);
        w.key("camera").value(r.rays.camera).key("shadow").value(r.rays.shadow);
        w.key("reflection").value(r.rays.reflection).key("refraction").value(r.rays.refraction);
        w.key("samples").value(r.rays.camera).key("done").value(r.done).endObject().endObject();
    }
}

void counterEvents(JsonWriter& w, const JobStats& job, double renderStart) {
    std::vector<double> ends;
    for (const TileRecord& r : job.tiles.tiles)
        if (r.worker >= 0 && r.done) ends.push_back(r.end);
    std::sort(ends.begin(), ends.end());
    for (size_t i = 0; i < ends.size(); ++i) {
        event(w, "C", "tiles done", nullptr, renderStart + ends[i] * 1e6, 0);
        w.key("args").beginObject().key("tiles").value(uint64_t(job.tilesResumed + i + 1)).endObject().endObject();
    }
    constexpr int kBins = 100;
    const double width = job.tiles.seconds / kBins;
    if (!(width > 0)) return;
    std::vector<double> rays(kBins, 0.0);
    for (const TileRecord& r : job.tiles.tiles) {
        if (r.worker < 0) continue;
        const double span = std::max(r.end - r.start, 1e-12), total = double(r.rays.total());
        for (int b = std::max(0, int(r.start / width)); b < kBins && b * width < r.end; ++b) {
            const double overlap = std::min(r.end, (b + 1) * width) - std::max(r.start, b * width);
            if (overlap > 0) rays[size_t(b)] += total * overlap / span;
        }
    }
    for (int b = 0; b <= kBins; ++b) {
        event(w, "C", "Mrays/s", nullptr, renderStart + b * width * 1e6, 0);
        w.key("args").beginObject().key("Mrays/s").value(b < kBins ? rays[size_t(b)] / width / 1e6 : 0.0).endObject().endObject();
    }
}

}  // namespace

std::string traceJson(const std::vector<JobStats>& jobs) {
    JsonWriter w(0);
    w.beginObject().key("traceEvents").beginArray();
    w.beginObject().key("name").value("process_name").key("ph").value("M").key("pid").value(1);
    w.key("args").beginObject().key("name").value(std::string("penumbra ") + kVersion).endObject().endObject();
    size_t lanes = 1;
    for (const JobStats& job : jobs) lanes = std::max(lanes, job.tiles.workers.size());
    for (size_t t = 0; t < lanes; ++t) threadName(w, int(t), t == 0 ? "worker 0 (main thread)" : "worker " + std::to_string(t));

    const Clock::time_point epoch = jobs.empty() || jobs[0].phases.empty() ? Clock::now() : jobs[0].phases[0].start;
    for (const JobStats& job : jobs) {
        for (const JobStats::Phase& p : job.phases) {
            event(w, "X", p.name, "phase", micros(p.start, epoch), 0);
            w.key("dur").value(p.seconds * 1e6).key("args").beginObject().key("scene").value(job.scene).endObject().endObject();
        }
        if (job.tiles.tiles.empty()) continue;
        const double renderStart = micros(job.tiles.start, epoch);
        tileEvents(w, job, renderStart);
        counterEvents(w, job, renderStart);
    }
    w.endArray().key("displayTimeUnit").value("ms").endObject();
    return w.text();
}

}  // namespace penumbra
