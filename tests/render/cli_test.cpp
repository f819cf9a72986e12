// The penumbra binary as a user meets it: exit status, batches where one scene fails, no
// output for a failed scene (and an existing file left alone), --stats JSON, --quiet, crop
// windows in the EXR, progress lines when stderr is not a terminal.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/cli_fixture.h"

namespace penumbra {
namespace {

namespace fs = std::filesystem;

class Cli : public CliFixture {
  protected:
    std::string good(const std::string& output) const {
        return R"({"film": {"width": 32, "height": 24}, "render": {"spp": 1},
                   "lights": [{"type": "point", "position": [0, 3, 0], "intensity": 5}],
                   "objects": [{"type": "quad", "corner": [-5, 0, -5], "edge_u": [0, 0, 10], "edge_v": [10, 0, 0]}],
                   "output": {"path": ")" + output + "\"}}";
    }
};

TEST_F(Cli, BatchReportsTheFailedSceneAndRendersTheRest) {
    write("good.json", good(path("good.exr")));
    write("bad.json", R"({"output": {"path": ")" + path("bad.exr") + R"("}, "render": {"spp": -1}})");
    const CliResult r = invoke(path("bad.json") + " " + path("good.json"));
    EXPECT_EQ(r.status, 1);
    // The column depends on the temporary folder's name, which holds the process id.
    EXPECT_NE(r.err.find("bad.json:1:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(": /render/spp: expected an integer 1…1048576, got -1"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("1 of 2 scenes failed"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(path("good.exr")));
    EXPECT_FALSE(fs::exists(path("bad.exr")));
}

TEST_F(Cli, FailedSceneLeavesAnExistingOutputAlone) {
    write("out.exr", "precious");
    write("bad.json", R"({"output": {"path": ")" + path("out.exr") +
                          R"("}, "objects": [{"type": "mesh", "file": "missing.obj"}]})");
    const CliResult r = invoke(path("bad.json"));
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find("/objects/0/file"), std::string::npos) << r.err;
    std::ifstream in(path("out.exr"));
    std::string content;
    in >> content;
    EXPECT_EQ(content, "precious");
    for (const auto& entry : fs::directory_iterator(dir_))
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST_F(Cli, BadPreviewViewFailsBeforeRenderingAndWritesNothing) {
    write("s.json", good(path("s.exr")));
    const CliResult r = invoke("--set output.view=Filmic --preview " + path("s.png") + " " + path("s.json"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("unknown view \"Filmic\""), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("100% ("), std::string::npos) << "rendered before failing: " << r.err;
    EXPECT_FALSE(fs::exists(path("s.exr")));
    EXPECT_FALSE(fs::exists(path("s.png")));
}

TEST_F(Cli, SyntaxErrorHasFileLineColumnAndNonZeroStatus) {
    write("broken.json", "{\n \"film\": {\"width\" 4}\n}");
    const CliResult r = invoke(path("broken.json"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find(path("broken.json") + ":2:19: "), std::string::npos) << r.err;
}

// Usage errors: status 1 and one "penumbra: error:" line with a short range, as every other
// error; numbers a scene key takes are checked by its table, with the key path.
TEST_F(Cli, UsageErrorsAreReported) {
    const auto usage = [&](const std::string& args, const std::string& message) {
        const CliResult r = invoke(args);
        EXPECT_EQ(r.status, 1) << args;
        EXPECT_EQ(r.err, "penumbra: error: " + message + "\nRun with --help for more information.\n") << args;
    };
    usage("", "scenes is required");
    usage("--resolution 64 x.json", "--resolution: expected WxH, e.g. 640x480, got \"64\"");
    usage("--spp abc x.json", "--spp: expected a whole number 0…18446744073709551615, got \"abc\"");
    usage("--spp 1e3 x.json", "--spp: expected a whole number 0…18446744073709551615, got \"1e3\"");
    usage("--seed -1 x.json", "--seed: expected a whole number 0…18446744073709551615, got \"-1\"");
    usage("--seed 18446744073709551616 x.json",
          "--seed: expected a whole number 0…18446744073709551615, got \"18446744073709551616\"");
    usage("-t 99999999999 x.json", "-t/--nthreads: expected a whole number 0…4096, got \"99999999999\"");
    usage("--pixelbounds 0,16,0,12],[1 x.json",
          "--pixelbounds: expected four comma-separated numbers x0,x1,y0,y1, got \"0,16,0,12],[1\"");
    usage("--cropwindow 0,1,0,1 --pixelbounds 0,4,0,4 x.json",
          "--cropwindow: and --pixelbounds both choose the pixels to render: give one of them");
    usage("--no-such-flag x.json", "The following argument was not expected: --no-such-flag");
    write("s.json", good(path("s.exr")));
    const CliResult zero = invoke("-q --spp 0 " + path("s.json"));
    EXPECT_EQ(zero.status, 1);
    EXPECT_NE(zero.err.find("(--set render.spp=0): /render/spp: expected an integer 1…1048576, got 0"), std::string::npos)
        << zero.err;
}

// A film that cannot fit in memory is refused before anything is allocated, with the figures.
TEST_F(Cli, RenderThatCannotFitInMemoryIsRefusedWithTheFigures) {
    write("s.json", good(path("s.exr")));
    const CliResult r = invoke(path("s.json") + " -q --resolution 65536x65536 --aovs depth,normal,albedo");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find(": /film: a 65536x65536 render needs about 256.0 GiB (film and AOVs 176.0 GiB, EXR and "
                         "preview conversion 80.0 GiB, BVH 0.0 GiB) but only "),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(path("s.exr")));
}

// A seed is a uint64: every value up to 2^64 − 1 reaches the EXR header exactly.
TEST_F(Cli, SeedsAboveTwoToTheSixtyThreeAreKeptExactly) {
    write("s.json", good(path("s.exr")));
    ASSERT_EQ(invoke("-q --seed 18446744073709551615 " + path("s.json")).status, 0);
    auto in = OIIO::ImageInput::open(path("s.exr"));
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().get_string_attribute("penumbra:seed"), "18446744073709551615");
}

TEST_F(Cli, StatsFileAndQuiet) {
    write("s.json", good(path("s.exr")));
    const CliResult r = invoke("--quiet --stats=" + path("stats.json") + " " + path("s.json"));
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.err, "");
    std::ifstream in(path("stats.json"));
    std::stringstream s;
    s << in.rdbuf();
    const std::string stats = s.str();
    for (const char* key : {"\"camera\": 768", "\"render\"", "\"build\"", "\"mrays_per_second\"", "\"peak_resident\"",
                            "\"threads\""})
        EXPECT_NE(stats.find(key), std::string::npos) << key << " in " << stats;
}

// scenes/forest.json: 40 instances of two prototypes (3 and 2 primitives), a floor quad and
// the quad light's face — every count from the scene file itself.
TEST_F(Cli, StatsCountInstancesAndEveryKind) {
    const CliResult r = invoke("--check --quiet --stats=" + path("stats.json") + " " PENUMBRA_SOURCE_DIR "/scenes/forest.json");
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream in(path("stats.json"));
    const nlohmann::json stats = nlohmann::json::parse(in)["scene_size"];
    EXPECT_EQ(stats["instances"], 40);
    EXPECT_EQ(stats["instanced_primitives"], 28 * 3 + 12 * 2);
    EXPECT_EQ(stats["prototype_cylinders"], 1);
    EXPECT_EQ(stats["prototype_cones"], 2);
    EXPECT_EQ(stats["prototype_spheres"], 1);
    EXPECT_EQ(stats["prototype_disks"], 1);
    EXPECT_EQ(stats["quads"], 1);
    EXPECT_EQ(stats["light_quads"], 1);
    EXPECT_EQ(stats["lights"], 2);
}

TEST_F(Cli, SummaryAndProgressWithoutTerminal) {
    write("s.json", good(path("s.exr")));
    const CliResult r = invoke(path("s.json"));
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.err.find("100% ("), std::string::npos) << r.err;
    for (const char* line : {"load", "BVH build", "render", "write", "rays", "Mrays/s", "peak", "threads"})
        EXPECT_NE(r.err.find(line), std::string::npos) << line << " in " << r.err;
}

TEST_F(Cli, PixelBoundsBecomeTheDataWindow) {
    write("s.json", good(path("s.exr")));
    ASSERT_EQ(invoke("-q --pixelbounds 4,20,3,11 --resolution 40x30 --aovs depth,normal -o " + path("crop.exr") + " " +
                  path("s.json")).status, 0);
    auto in = OIIO::ImageInput::open(path("crop.exr"));
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& spec = in->spec();
    EXPECT_EQ(spec.full_width, 40);
    EXPECT_EQ(spec.full_height, 30);
    EXPECT_EQ(spec.x, 4);
    EXPECT_EQ(spec.y, 3);
    EXPECT_EQ(spec.width, 16);
    EXPECT_EQ(spec.height, 8);
    EXPECT_EQ(spec.nchannels, 8);  // R G B A Z N.X N.Y N.Z
    EXPECT_EQ(spec.channelnames[4], "Z");
}

}  // namespace
}  // namespace penumbra
