// The tile scheduler under renders (integrator/tile_scheduler.h): any order and partitioner
// gives the same bits; the per-tile records and per-thread totals add up to the render's
// totals and to what the image itself counts; the cost AOV is each pixel's share of the busy
// time; an interrupt stops the render with whole tiles done, and resuming the log (in memory or
// through a checkpoint file) ends with the image an uninterrupted render makes, bit for bit.
#include <gtest/gtest.h>

#include <sched.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "accel/accel.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/parallel.h"
#include "integrator/checkpoint.h"
#include "integrator/renderer.h"
#include "support/render_text.h"

namespace penumbra {
namespace {

namespace fs = std::filesystem;

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

const std::string kDefault = PENUMBRA_SOURCE_DIR "/scenes/default.json";
const std::string kSpecular = PENUMBRA_SOURCE_DIR "/scenes/specular.json";
const std::vector<std::string> kSmall = {"film.width=96", "film.height=72", "render.spp=4", "render.tile_size=8",
                                         "output.aovs=[\"depth\",\"normal\",\"albedo\",\"samples\",\"spp\",\"error\"]"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
    base.insert(base.end(), more.begin(), more.end());
    return base;
}

template <typename T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// Every channel but cost (a timing), byte for byte.
void expectSameImage(const Film& a, const Film& b) {
    EXPECT_TRUE(sameBytes(a.rgbBuffer(), b.rgbBuffer()));
    EXPECT_TRUE(sameBytes(a.alphaBuffer(), b.alphaBuffer()));
    EXPECT_TRUE(sameBytes(a.depthBuffer(), b.depthBuffer()));
    EXPECT_TRUE(sameBytes(a.normalBuffer(), b.normalBuffer()));
    EXPECT_TRUE(sameBytes(a.albedoBuffer(), b.albedoBuffer()));
    EXPECT_TRUE(sameBytes(a.samplesBuffer(), b.samplesBuffer()));
    EXPECT_TRUE(sameBytes(a.sppBuffer(), b.sppBuffer()));
    EXPECT_TRUE(sameBytes(a.errorBuffer(), b.errorBuffer()));
}

TEST(Scheduler, EveryOrderAndPartitionerGivesTheSameBits) {
    const std::string text = readFile(kSpecular);
    const Rendered reference = renderText(text, kSmall, 2);
    for (const char* order : {"scanline", "spiral", "morton", "hilbert", "cost"})
        for (const char* partitioner : {"simple", "auto", "static", "queue"}) {
            SCOPED_TRACE(std::string(order) + ", " + partitioner);
            const Rendered r = renderText(text,
                                          with(kSmall, {std::string("render.tile_order=\"") + order + "\"",
                                                        std::string("render.partitioner=\"") + partitioner + "\""}),
                                          2);
            expectSameImage(*reference.film, *r.film);
            EXPECT_EQ(r.stats.rays.total(), reference.stats.rays.total());
        }
}

TEST(Scheduler, PerThreadFiguresAddUpToTheTotals) {
    const Rendered r = renderText(readFile(kDefault), kSmall, 2);
    const TileLog& log = r.stats.log;
    ASSERT_EQ(log.workers.size(), size_t(std::min(2, hardwareThreads())));
    RayCounts byWorker, byTile;
    uint64_t tiles = 0;
    double busy = 0;
    for (const WorkerTotals& w : log.workers) {
        byWorker += w.rays;
        tiles += w.tiles;
        busy += w.busySeconds;
        EXPECT_LE(w.busySeconds, log.seconds);
        EXPECT_LE(w.lastEnd, log.seconds);
    }
    for (const TileRecord& t : log.tiles) {
        EXPECT_TRUE(t.done);
        EXPECT_GE(t.worker, 0);
        EXPECT_LE(t.start, t.end);
        byTile += t.rays;
    }
    EXPECT_EQ(tiles, log.tiles.size());
    EXPECT_EQ(byWorker.total(), r.stats.rays.total());
    EXPECT_EQ(byTile.total(), r.stats.rays.total());
    EXPECT_EQ(byWorker.shadow, r.stats.rays.shadow);
    EXPECT_EQ(byWorker.camera, uint64_t(96 * 72 * 4));
    EXPECT_LE(busy, double(log.workers.size()) * log.seconds);
    EXPECT_GE(log.imbalance(), 1.0);
    EXPECT_GE(log.tailSeconds(), 0.0);
    EXPECT_LE(log.tailSeconds(), log.seconds);
}

TEST(Scheduler, WorkCountersAgreeWithTheImage) {
    // The default scene is all matte with no specular lobes: every closest hit is a camera
    // sample's first hit, and every hit on a non-emitter is one shading point (one direct-light
    // estimate, one histogram entry). The image's alpha·spp counts the camera samples that hit.
    const Rendered r = renderText(readFile(kDefault), kSmall, 2);
    const WorkCounters work = r.stats.log.work();
    const Accel accel(r.scene.scene.geometries);
    uint64_t hits = 0, surfaceHits = 0, points = 0;
    for (size_t k = 0; k < accel.kinds().size(); ++k) {
        hits += work.hits[k];
        if (accel.kinds()[k].name != "light quads") surfaceHits += work.hits[k];
    }
    for (uint64_t n : work.shadowRaysPerPoint) points += n;
    double alphaSamples = 0;
    for (float a : r.film->alphaBuffer()) alphaSamples += double(a) * 4;
    EXPECT_EQ(hits, uint64_t(std::llround(alphaSamples)));
    EXPECT_EQ(points, surfaceHits);
    EXPECT_GT(points, 0u);
    // 8 rays for the quad light and 1 for the point light, fewer where a light is behind the
    // surface: every point in the bins of 0 … 15 rays, most in that of 8 … 15.
    for (int b = WorkCounters::shadowBin(16); b < WorkCounters::kShadowBins; ++b) EXPECT_EQ(work.shadowRaysPerPoint[b], 0u);
    EXPECT_GT(work.shadowRaysPerPoint[WorkCounters::shadowBin(9)], points / 2);
}

// The bins as documented (work_counters.h): 0 rays alone, then 2^(b-1) … 2^b − 1, the last bin
// everything above — checked at every bin's edges.
TEST(Scheduler, ShadowBinsArePowersOfTwo) {
    EXPECT_EQ(WorkCounters::shadowBin(-3), 0);
    EXPECT_EQ(WorkCounters::shadowBin(0), 0);
    for (int b = 1; b < WorkCounters::kShadowBins - 1; ++b) {
        EXPECT_EQ(WorkCounters::shadowBin(1 << (b - 1)), b);
        EXPECT_EQ(WorkCounters::shadowBin((1 << b) - 1), b);
    }
    const int last = WorkCounters::kShadowBins - 1;
    EXPECT_EQ(WorkCounters::shadowBin(1 << (last - 1)), last);
    EXPECT_EQ(WorkCounters::shadowBin(std::numeric_limits<int>::max()), last);
}

TEST(Scheduler, AnalyticPrimitiveTestsAreCounted) {
    const Rendered r = renderText(readFile(PENUMBRA_SOURCE_DIR "/scenes/cones.json"), kSmall, 2);
    const WorkCounters work = r.stats.log.work();
    const Accel accel(r.scene.scene.geometries);
    for (size_t k = 0; k < accel.kinds().size(); ++k) {
        const Accel::Kind& kind = accel.kinds()[k];
        SCOPED_TRACE(kind.name);
        EXPECT_EQ(kind.analytic, kind.name != "quads" && kind.name != "light quads");
        if (kind.analytic) EXPECT_GE(work.primitiveTests[k], work.hits[k]);  // every hit was a test
        else EXPECT_EQ(work.primitiveTests[k], 0u);
    }
}

TEST(Scheduler, CostAovIsEachPixelsShareOfTheBusyTime) {
    const Rendered r = renderText(readFile(kSpecular), with(kSmall, {"output.aovs=[\"cost\"]"}), 2);
    const std::vector<float>& cost = r.film->costBuffer();
    ASSERT_EQ(cost.size(), size_t(96 * 72));
    double sum = 0;
    for (float c : cost) {
        ASSERT_TRUE(std::isfinite(c));
        ASSERT_GE(c, 0.0f);
        sum += c;
    }
    double busy = 0;
    for (const WorkerTotals& w : r.stats.log.workers) busy += w.busySeconds;
    // Pixel times nest inside tile times on the same clock, so the sum cannot exceed the busy
    // time (float rounding aside); what is missing is the loop around the pixels — 0–5 % on a
    // quiet machine, more when the thread is preempted between two pixels (a loaded CI host), so
    // the lower bound leaves room for that: a cost AOV missing a quarter of the pixels still fails it.
    EXPECT_LE(sum, busy * 1.001);
    EXPECT_GE(sum, busy * 0.80);
}

// Requests an interrupt once `after` tiles have finished.
struct InterruptAfter final : TileObserver {
    explicit InterruptAfter(size_t n) : after(n) {}
    void tileFinished(size_t, const TileRecord&) override {
        if (++finished == after) requestInterrupt(SIGINT);
    }
    size_t after;
    std::atomic<size_t> finished{0};
};

struct Job {
    LoadedScene scene;
    std::unique_ptr<Accel> accel;
    std::unique_ptr<PerspectiveCamera> camera;
    std::unique_ptr<Film> film;

    explicit Job(const std::vector<std::string>& overrides)
        : scene(loadSceneFromText(readFile(kSpecular), "specular.json", PENUMBRA_SOURCE_DIR "/scenes", overrides)),
          accel(std::make_unique<Accel>(scene.scene.geometries)),
          camera(std::make_unique<PerspectiveCamera>(scene.camera, scene.film.width, scene.film.height)) {
        newFilm();
    }
    void newFilm() { film = std::make_unique<Film>(scene.film.width, scene.film.height, scene.film.window, scene.output.aovs); }
    RenderStats render(const RenderOptions& options) {
        return renderImage(scene.scene, *accel, *camera, scene.render, *film, options);
    }
};

// --pin-threads: every index runs on the CPU of its worker's slot (sched_getcpu reads where the
// kernel really ran it), for every partitioner, and the caller has its own mask back afterwards.
TEST(Scheduler, PinnedWorkersRunOnTheirSlotsCpu) {
    const auto mask = [] {
        cpu_set_t set;
        CPU_ZERO(&set);
        sched_getaffinity(0, sizeof set, &set);
        std::vector<int> cpus;
        for (int c = 0; c < CPU_SETSIZE; ++c)
            if (CPU_ISSET(c, &set)) cpus.push_back(c);
        return cpus;
    };
    const std::vector<int> allowed = mask();
    ASSERT_FALSE(allowed.empty());
    ThreadLimit limit(2);
    for (Partitioner p : {Partitioner::Simple, Partitioner::Auto, Partitioner::Static, Partitioner::Queue}) {
        std::atomic<int> misplaced{0}, runs{0};
        parallelForWorkers(
            256,
            [&](size_t, int worker) {
                // Long enough per index for the other worker to join the loop.
                volatile double x = 0;
                for (int k = 0; k < 20000; ++k) x = x + std::sqrt(double(k));
                if (sched_getcpu() != allowed[size_t(worker) % allowed.size()]) ++misplaced;
                ++runs;
            },
            {p, true});
        EXPECT_EQ(runs.load(), 256);
        EXPECT_EQ(misplaced.load(), 0) << "partitioner " << int(p);
        EXPECT_EQ(mask(), allowed) << "the caller keeps a one-CPU mask after the loop";
    }
}

TEST(Scheduler, InterruptLeavesWholeTilesAndResumingIsBitIdentical) {
    const ThreadLimit two(2);
    const std::vector<std::string> settings = with(kSmall, {"render.partitioner=\"queue\""});
    Job full(settings);
    const RenderStats uninterrupted = full.render({});

    Job job(settings);
    InterruptAfter observer(20);
    RenderOptions first;
    first.observer = &observer;
    const RenderStats interrupted = job.render(first);
    clearInterrupt();
    const TileLog& log = interrupted.log;
    EXPECT_TRUE(log.interrupted);
    EXPECT_EQ(log.interruptSignal, SIGINT);
    // The tiles that had started when the request came finish; none starts after it.
    EXPECT_GE(log.doneCount(), 20u);
    EXPECT_LE(log.doneCount(), 20u + log.workers.size());
    EXPECT_LT(log.doneCount(), log.tiles.size());

    RenderOptions second;
    second.resume = &log;
    const RenderStats resumed = job.render(second);
    EXPECT_FALSE(resumed.log.interrupted);
    EXPECT_EQ(resumed.log.doneCount(), resumed.log.tiles.size());
    expectSameImage(*full.film, *job.film);
    // Each tile traced once over the two runs: together they traced the uninterrupted render's rays.
    EXPECT_EQ(interrupted.rays.total() + resumed.rays.total(), uninterrupted.rays.total());
}

class Checkpoint : public testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("penumbra_checkpoint_" + std::to_string(::getpid()) + "_" +
                                            testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    // An interrupted render of `job`, its checkpoint written to `file`.
    TileLog interruptInto(Job& job, const std::string& file, const RenderFingerprint& fingerprint) {
        InterruptAfter observer(10);
        RenderOptions options;
        options.observer = &observer;
        const RenderStats stats = job.render(options);
        clearInterrupt();
        writeCheckpoint(file, fingerprint, *job.film, tileGridOf(*job.film, job.scene.render), stats.log);
        return stats.log;
    }
    // The Error readCheckpoint throws, or "" when it reads.
    std::string refusal(const std::string& file, const RenderFingerprint& fingerprint, Job& job) {
        try {
            job.newFilm();
            readCheckpoint(file, fingerprint, *job.film, tileGridOf(*job.film, job.scene.render));
        } catch (const Error& e) {
            return e.what();
        }
        return "";
    }

    fs::path dir_;
};

const RenderFingerprint kPrint = {{"scene file", 1}, {"flags", 2}};

TEST_F(Checkpoint, ResumingFromTheFileIsBitIdentical) {
    const ThreadLimit two(2);
    const std::vector<std::string> settings = with(kSmall, {"output.aovs=[\"depth\",\"normal\",\"albedo\",\"samples\",\"spp\",\"error\",\"cost\"]"});
    Job full(settings);
    full.render({});
    Job job(settings);
    const TileLog before = interruptInto(job, path("c.checkpoint"), kPrint);

    Job resumedJob(settings);  // a new process in all but name: a fresh film and accel
    const TileLog restored = readCheckpoint(path("c.checkpoint"), kPrint, *resumedJob.film,
                                            tileGridOf(*resumedJob.film, resumedJob.scene.render));
    EXPECT_EQ(restored.doneCount(), before.doneCount());
    EXPECT_EQ(restored.doneRays().total(), before.doneRays().total());
    EXPECT_EQ(restored.doneRanges(), before.doneRanges());
    // The restored tiles' cost is the first run's, to the bit.
    for (size_t t = 0; t < restored.tiles.size(); ++t) {
        if (!restored.tiles[t].done) continue;
        const PixelBounds b = tileGridOf(*job.film, job.scene.render).bounds(t);
        ASSERT_EQ(resumedJob.film->pixel(b.x0, b.y0).cost, job.film->pixel(b.x0, b.y0).cost);
    }
    RenderOptions options;
    options.resume = &restored;
    resumedJob.render(options);
    expectSameImage(*full.film, *resumedJob.film);
}

TEST_F(Checkpoint, AnotherRenderIsRefusedSayingWhatDiffers) {
    Job job(kSmall);
    interruptInto(job, path("c.checkpoint"), kPrint);
    EXPECT_EQ(refusal(path("c.checkpoint"), kPrint, job), "");
    EXPECT_NE(refusal(path("c.checkpoint"), {{"scene file", 9}, {"flags", 2}}, job).find("(not the same scene file)"),
              std::string::npos);
    EXPECT_NE(refusal(path("c.checkpoint"), {{"scene file", 1}, {"flags", 3}}, job).find("not the same flags"),
              std::string::npos);
    EXPECT_NE(refusal(path("c.checkpoint"), {{"scene file", 1}}, job).find("another version of Penumbra"),
              std::string::npos);
    Job otherAovs(with(kSmall, {"output.aovs=[\"depth\"]"}));
    EXPECT_NE(refusal(path("c.checkpoint"), kPrint, otherAovs).find("AOVs depth,normal,albedo,samples,spp,error, now depth"),
              std::string::npos)
        << refusal(path("c.checkpoint"), kPrint, otherAovs);
    Job otherTiles(with(kSmall, {"render.tile_size=16"}));
    EXPECT_NE(refusal(path("c.checkpoint"), kPrint, otherTiles).find("tile size 8, now 16"), std::string::npos);
    Job otherSize(with(kSmall, {"film.width=97"}));
    EXPECT_NE(refusal(path("c.checkpoint"), kPrint, otherSize).find("image size 96x72, now 97x72"), std::string::npos);
}

TEST_F(Checkpoint, DamagedTruncatedMissingAndForeignFilesAreRefused) {
    Job job(kSmall);
    interruptInto(job, path("c.checkpoint"), kPrint);
    std::string bytes = readFile(path("c.checkpoint"));
    bytes[bytes.size() / 2] ^= 0x10;
    std::ofstream(path("damaged"), std::ios::binary) << bytes;
    EXPECT_NE(refusal(path("damaged"), kPrint, job).find("damaged (its checksum does not match)"), std::string::npos);
    std::ofstream(path("truncated"), std::ios::binary) << readFile(path("c.checkpoint")).substr(0, 1000);
    EXPECT_NE(refusal(path("truncated"), kPrint, job).find("damaged"), std::string::npos);
    std::ofstream(path("foreign"), std::ios::binary) << "{\"not\": \"a checkpoint\"}";
    EXPECT_NE(refusal(path("foreign"), kPrint, job).find("not a Penumbra checkpoint"), std::string::npos);
    EXPECT_NE(refusal(path("missing"), kPrint, job).find("missing"), std::string::npos);
}

}  // namespace
}  // namespace penumbra
