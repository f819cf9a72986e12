// What `penumbra` reports about its threads, as a user reads it: the --trace file is valid
// trace-event JSON with one lane per worker thread and every tile exactly once; the per-thread
// --stats figures add up to the totals; `penumbra bench` runs and writes its JSON.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "support/subprocess.h"

namespace penumbra {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::readText;

class Profiling : public testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("penumbra_profiling_" + std::to_string(::getpid()) + "_" +
                                            testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    int run(const std::vector<std::string>& args) const {
        return test::runPenumbra(args, path("stdout.txt"), path("stderr.txt"));
    }
    json readJson(const std::string& name) const { return json::parse(readText(path(name))); }

    fs::path dir_;
};

const std::string kScenes = PENUMBRA_SOURCE_DIR "/scenes/";
const std::vector<std::string> kSmall = {"-q", "-t", "2", "--resolution", "80x60", "--spp", "2", "--set", "output.preview=null"};

// The scene first: --set and --aovs take every word up to the next flag.
std::vector<std::string> with(const std::vector<std::string>& base, std::vector<std::string> sceneAndMore) {
    sceneAndMore.insert(sceneAndMore.end(), base.begin(), base.end());
    return sceneAndMore;
}

TEST_F(Profiling, TraceHasOneLanePerWorkerAndEveryTileOnce) {
    ASSERT_EQ(run(with(kSmall, {kScenes + "cones.json", "-o", path("a.exr"), "--set", "render.tile_size=8", "--trace",
                                path("trace.json"), "--stats=" + path("stats.json")})),
              0)
        << readText(path("stderr.txt"));
    const json trace = readJson("trace.json");
    const json stats = readJson("stats.json");
    const int threads = stats["threads"];
    ASSERT_TRUE(trace["traceEvents"].is_array());
    std::set<int> namedLanes, tileLanes;
    std::map<int, int> tileSeen;
    std::set<std::string> phases;
    int counters = 0;
    for (const json& e : trace["traceEvents"]) {
        ASSERT_TRUE(e.contains("name") && e.contains("ph") && e.contains("pid")) << e;
        const std::string ph = e["ph"];
        if (ph == "M" && e["name"] == "thread_name") namedLanes.insert(int(e["tid"]));
        if (ph == "C") {
            ++counters;
            ASSERT_TRUE(e["args"].is_object());
        }
        if (ph != "X") continue;
        ASSERT_GE(double(e["ts"]), 0.0);
        ASSERT_GE(double(e["dur"]), 0.0);
        if (e["cat"] == "phase") phases.insert(std::string(e["name"]));
        if (e["cat"] != "tile") continue;
        tileLanes.insert(int(e["tid"]));
        ++tileSeen[int(e["args"]["tile"])];
        EXPECT_EQ(e["args"]["samples"], e["args"]["camera"]);
        EXPECT_TRUE(bool(e["args"]["done"]));
    }
    EXPECT_EQ(int(namedLanes.size()), threads);
    for (int lane : tileLanes) EXPECT_TRUE(namedLanes.count(lane)) << lane;
    const int tiles = stats["tiles"]["total"];
    EXPECT_EQ(tiles, 10 * 8);  // 80x60 in tiles of 8
    ASSERT_EQ(int(tileSeen.size()), tiles);
    for (const auto& [tile, seen] : tileSeen) {
        EXPECT_GE(tile, 0);
        EXPECT_LT(tile, tiles);
        EXPECT_EQ(seen, 1) << tile;
    }
    EXPECT_EQ(phases, (std::set<std::string>{"load", "build", "render", "write"}));
    EXPECT_GT(counters, tiles);  // "tiles done" at each tile's end, and the rays/s bins
}

TEST_F(Profiling, PerThreadStatsAddUpToTheTotals) {
    ASSERT_EQ(run(with(kSmall, {kScenes + "default.json", "-o", path("a.exr"), "--stats=" + path("stats.json")})), 0)
        << readText(path("stderr.txt"));
    const json stats = readJson("stats.json");
    ASSERT_EQ(stats["per_thread"].size(), size_t(int(stats["threads"])));
    uint64_t rays = 0, tiles = 0;
    for (const json& t : stats["per_thread"]) {
        rays += uint64_t(t["rays"]);
        tiles += uint64_t(t["tiles"]);
        EXPECT_GE(double(t["busy_seconds"]), 0.0);
        EXPECT_GE(double(t["idle_seconds"]), 0.0);
        EXPECT_LE(double(t["busy_seconds"]) + double(t["idle_seconds"]), double(stats["seconds"]["render"]) * 1.001);
    }
    EXPECT_EQ(rays, uint64_t(stats["rays"]["total"]));
    EXPECT_EQ(tiles, uint64_t(stats["tiles"]["total"]));
    EXPECT_EQ(uint64_t(stats["tiles"]["done"]), uint64_t(stats["tiles"]["total"]));
    EXPECT_GE(double(stats["load_balance"]["imbalance"]), 1.0);
    EXPECT_GE(double(stats["load_balance"]["tail_seconds"]), 0.0);
    // Meshes are traced inside Embree: hits counted, primitive tests not visible.
    EXPECT_TRUE(stats["intersector_calls"]["triangles"]["primitive_tests"].is_null());
    EXPECT_GT(uint64_t(stats["intersector_calls"]["triangles"]["hits"]), 0u);
    uint64_t points = 0;
    for (const auto& [bin, n] : stats["shadow_rays_per_point"].items()) points += uint64_t(n);
    EXPECT_GT(points, 0u);
    EXPECT_FALSE(std::string(stats["embree"]["isa"]).empty());
    EXPECT_FALSE(std::string(stats["embree"]["version"]).empty());
    EXPECT_EQ(stats["interrupted_by"], "");
}

TEST_F(Profiling, AnalyticKindsCountTheirPrimitiveTests) {
    ASSERT_EQ(run(with(kSmall, {kScenes + "cones.json", "-o", path("a.exr"), "--stats=" + path("stats.json"),
                                "--pin-threads", "--embree-config", "isa=sse4.2"})),
              0)
        << readText(path("stderr.txt"));
    const json stats = readJson("stats.json");
    for (const char* kind : {"cones", "cylinders", "spheres", "disks"})
        EXPECT_GE(uint64_t(stats["intersector_calls"][kind]["primitive_tests"]),
                  uint64_t(stats["intersector_calls"][kind]["hits"]))
            << kind;
    EXPECT_EQ(stats["embree"]["config"], "isa=sse4.2");
    EXPECT_EQ(stats["embree"]["isa"], "SSE4.2");  // the configuration restricts what Embree may use
    EXPECT_TRUE(bool(stats["tbb"]["pinned_threads"]));
}

TEST_F(Profiling, CostAovIsWritten) {
    ASSERT_EQ(run(with(kSmall, {kScenes + "cones.json", "-o", path("a.exr"), "--aovs", "cost"})), 0)
        << readText(path("stderr.txt"));
    EXPECT_NE(readText(path("a.exr")).find("cost.Y"), std::string::npos);
}

TEST_F(Profiling, BenchRunsAndWritesItsJson) {
    ASSERT_EQ(run({"bench", "--repeats", "2", "--warmup", "0", "--resolution", "24x16", "--spp", "1", "-t", "2", "--json",
                   path("bench.json")}),
              0)
        << readText(path("stderr.txt"));
    const json bench = readJson("bench.json");
    EXPECT_FALSE(std::string(bench["machine"]["cpu"]).empty());
    EXPECT_GE(int(bench["machine"]["cpus"]), 1);
    EXPECT_FALSE(std::string(bench["machine"]["embree_isa"]).empty());
    ASSERT_EQ(bench["scenes"].size(), 3u);
    std::set<std::string> kinds;
    for (const json& s : bench["scenes"]) {
        kinds.insert(std::string(s["kind"]));
        EXPECT_EQ(int(s["width"]), 24);
        EXPECT_EQ(s["samples_per_second"]["runs"].size(), 2u);
        EXPECT_GT(double(s["samples_per_second"]["median"]), 0.0);
        EXPECT_LE(double(s["mrays_per_second"]["min"]), double(s["mrays_per_second"]["median"]));
        EXPECT_LE(double(s["mrays_per_second"]["median"]), double(s["mrays_per_second"]["max"]));
        EXPECT_EQ(uint64_t(s["samples_per_render"]), 24u * 16u);
    }
    EXPECT_EQ(kinds, (std::set<std::string>{"shadows", "specular", "large"}));
    EXPECT_NE(readText(path("stderr.txt")).find("samples/s"), std::string::npos);
}

}  // namespace
}  // namespace penumbra
