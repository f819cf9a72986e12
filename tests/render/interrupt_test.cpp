// SIGINT / SIGTERM during a render, as a user (or a farm's job manager) sends them: the process
// stops within a second or two with status 128 + signal, leaving an EXR of the tiles done whose
// header says it is partial and which tiles it holds, and a checkpoint beside it — also when it
// was started with SIGINT ignored, as shells start background jobs. `--resume` then finishes
// the render, and the result equals an uninterrupted render in every channel, bit for bit (with
// the compositing layers too: the checkpoint holds them); a
// checkpoint of another scene or other settings is refused, saying which.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "support/subprocess.h"

namespace penumbra {
namespace {

namespace fs = std::filesystem;
using test::readText;

const std::string kScene = PENUMBRA_SOURCE_DIR "/scenes/specular.json";
// About 3 s on two busy cores: long enough to interrupt, short enough to finish twice; a Debug
// (sanitizer) build is some ten times slower, so it takes fewer samples.
#ifdef NDEBUG
const char* const kSpp = "256";
#else
const char* const kSpp = "24";
#endif
const std::vector<std::string> kSettings = {"--resolution", "128x96", "--spp", kSpp, "--set", "output.preview=null"};
const std::string kAovs = "depth,normal,albedo,samples,spp,error";
// Every compositing layer too (the checkpoint holds their buffer): all but cost, a timing.
const std::string kLayerAovs = kAovs + ",diffuse_direct,specular_direct,reflection,transmission,emission,light_groups,"
                                       "shadow,P,material_id,crypto_material,object_id,crypto_object";

struct Image {
    OIIO::ImageSpec spec;
    std::vector<float> pixels;  // every channel, as float (half channels convert exactly)
};

Image readImage(const std::string& path) {
    Image image;
    auto in = OIIO::ImageInput::open(path);
    if (!in) return image;
    image.spec = in->spec();
    image.pixels.resize(size_t(image.spec.width) * size_t(image.spec.height) * size_t(image.spec.nchannels));
    in->read_image(0, 0, 0, image.spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data());
    return image;
}

class Interrupt : public testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("penumbra_interrupt_" + std::to_string(::getpid()) + "_" +
                                            testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    std::vector<std::string> args(const std::string& out, std::vector<std::string> more = {},
                                  const std::string& aovs = kAovs) const {
        std::vector<std::string> a = {kScene, "-o", path(out), "--aovs", aovs};
        a.insert(a.end(), kSettings.begin(), kSettings.end());
        a.insert(a.end(), more.begin(), more.end());
        return a;
    }
    int run(const std::vector<std::string>& a) const { return test::runPenumbra(a, path("stdout.txt"), path("stderr.txt")); }

    // Starts a render into `out`, sends `signal` once a tenth of it is done, and returns the
    // exit status; `seconds` is how long the process took to end after the signal.
    int interrupt(const std::string& out, int signal, bool ignoreSigint, double& seconds,
                  std::vector<std::string> more = {}, const std::string& aovs = kAovs) const {
        more.insert(more.end(), {"-t", "2"});
        const pid_t pid = test::startPenumbra(args(out, more, aovs), path("stderr.txt"), ignoreSigint);
        EXPECT_GT(pid, 0);
        // A progress line after the first (0 %): some tiles are done. Which percentage comes first
        // depends on the machine's load, so any will do.
        EXPECT_TRUE(test::waitForText(path("stderr.txt"), "% (", 60, 2)) << readText(path("stderr.txt"));
        const auto sent = std::chrono::steady_clock::now();
        kill(pid, signal);
        const int status = test::waitFor(pid, 60);
        seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
        return status;
    }

    // The partial image of output `out` ("out.exr" → "out.partial.exr") and its checkpoint.
    void expectPartial(const std::string& out, const char* signalName) const {
        auto in = OIIO::ImageInput::open(path(out.substr(0, out.size() - 4) + ".partial.exr"));
        ASSERT_TRUE(in) << "no partial EXR";
        const OIIO::ImageSpec& spec = in->spec();
        EXPECT_EQ(spec.get_int_attribute("penumbra:partial", -1), 1);
        const int total = spec.get_int_attribute("penumbra:tilesTotal"), done = spec.get_int_attribute("penumbra:tilesDoneCount");
        EXPECT_EQ(total, 48);  // 128x96 in tiles of 16
        EXPECT_GT(done, 0);
        EXPECT_LT(done, total);
        EXPECT_NEAR(spec.get_float_attribute("penumbra:progress"), float(done) / float(total), 1e-6);
        EXPECT_EQ(spec.get_string_attribute("penumbra:interruptedBy"), signalName);
        // The ranges name exactly `done` tiles, each below `total`.
        int named = 0;
        std::string ranges = spec.get_string_attribute("penumbra:tilesDone");
        for (size_t at = 0; at < ranges.size();) {
            const size_t comma = std::min(ranges.find(',', at), ranges.size());
            const std::string range = ranges.substr(at, comma - at);
            const size_t dash = range.find('-');
            const int lo = std::stoi(range.substr(0, dash)), hi = dash == std::string::npos ? lo : std::stoi(range.substr(dash + 1));
            EXPECT_LE(lo, hi);
            EXPECT_LT(hi, total);
            named += hi - lo + 1;
            at = comma + 1;
        }
        EXPECT_EQ(named, done) << ranges;
        EXPECT_TRUE(fs::exists(path(out) + ".checkpoint"));
        for (const auto& entry : fs::directory_iterator(dir_))
            EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
    }

    // Interrupts a render with `aovs`, resumes it, renders it uninterrupted, and compares every
    // channel of the two, bit for bit.
    void expectResumedIsUninterrupted(const std::string& aovs, int channels) const {
        double seconds = 0;
        ASSERT_EQ(interrupt("resumed.exr", SIGINT, false, seconds, {}, aovs), 130);
        ASSERT_EQ(run(args("resumed.exr", {"--resume", "-t", "2"}, aovs)), 0) << readText(path("stderr.txt"));
        EXPECT_NE(readText(path("stderr.txt")).find("resumed from"), std::string::npos);
        EXPECT_FALSE(fs::exists(path("resumed.exr.checkpoint")));  // consumed
        EXPECT_FALSE(fs::exists(path("resumed.partial.exr")));     // replaced by the complete image
        ASSERT_EQ(run(args("full.exr", {"-t", "2"}, aovs)), 0);
        const Image resumed = readImage(path("resumed.exr")), full = readImage(path("full.exr"));
        ASSERT_EQ(resumed.spec.nchannels, channels);
        EXPECT_EQ(resumed.spec.channelnames, full.spec.channelnames);
        ASSERT_EQ(resumed.pixels.size(), full.pixels.size());
        EXPECT_EQ(std::memcmp(resumed.pixels.data(), full.pixels.data(), full.pixels.size() * sizeof(float)), 0);
        auto in = OIIO::ImageInput::open(path("resumed.exr"));
        EXPECT_EQ(in->spec().get_int_attribute("penumbra:partial", -1), 0);
        EXPECT_EQ(in->spec().get_int_attribute("penumbra:tilesDoneCount"), 48);
    }

    fs::path dir_;
};

// The process must end soon after the signal; this bound is generous (the render gives tiles
// still running 0.5 s, then writes), only a loaded machine comes near it.
constexpr double kPromptly = 5.0;

TEST_F(Interrupt, SigintWritesAPartialExrAndACheckpoint) {
    double seconds = 0;
    std::ofstream(path("out.exr")) << "an earlier, complete image";
    EXPECT_EQ(interrupt("out.exr", SIGINT, false, seconds), 130) << readText(path("stderr.txt"));
    EXPECT_LT(seconds, kPromptly);
    expectPartial("out.exr", "SIGINT");
    // The partial image goes beside the output: an existing one is never replaced by it.
    EXPECT_EQ(readText(path("out.exr")), "an earlier, complete image");
    EXPECT_NE(readText(path("stderr.txt")).find("interrupted by SIGINT"), std::string::npos) << readText(path("stderr.txt"));
}

TEST_F(Interrupt, SigintIsHonouredWhenTheShellStartedItIgnored) {
    double seconds = 0;
    EXPECT_EQ(interrupt("out.exr", SIGINT, true, seconds), 130) << readText(path("stderr.txt"));
    EXPECT_LT(seconds, kPromptly);
    expectPartial("out.exr", "SIGINT");
}

TEST_F(Interrupt, SigtermWritesAPartialExrAndACheckpoint) {
    double seconds = 0;
    EXPECT_EQ(interrupt("out.exr", SIGTERM, false, seconds), 143) << readText(path("stderr.txt"));
    EXPECT_LT(seconds, kPromptly);
    expectPartial("out.exr", "SIGTERM");
}

TEST_F(Interrupt, ResumeEndsWithTheUninterruptedImageBitForBit) {
    expectResumedIsUninterrupted(kAovs, 14);  // R G B A Z N.XYZ albedo.RGB samples spp error
}

TEST_F(Interrupt, ResumeWithCompositingLayersEndsWithTheUninterruptedImageBitForBit) {
    // The 14 above; 5 light paths and specular.json's one light group, RGB each; the group's 7
    // shadow channels; P; material_id and object_id; two Cryptomattes of 12.
    expectResumedIsUninterrupted(kLayerAovs, 14 + 6 * 3 + 7 + 3 + 2 + 2 * 12);
}

TEST_F(Interrupt, ACheckpointOfAnotherSceneOrOtherSettingsIsRefused) {
    double seconds = 0;
    ASSERT_EQ(interrupt("out.exr", SIGINT, false, seconds), 130);
    const std::string partial = readText(path("out.partial.exr"));
    EXPECT_EQ(run(args("out.exr", {"--resume", "--set", "render.spp=64"})), 1);
    EXPECT_NE(readText(path("stderr.txt")).find("out.exr.checkpoint: the checkpoint is of another render (not the same "
                                                "scene-changing flags"),
              std::string::npos)
        << readText(path("stderr.txt"));
    std::ofstream(path("other.json")) << readText(kScene) << "\n// another scene\n";
    std::vector<std::string> other = args("out.exr", {"--resume"});
    other[0] = path("other.json");
    EXPECT_EQ(run(other), 1);
    EXPECT_NE(readText(path("stderr.txt")).find("(not the same scene file)"), std::string::npos) << readText(path("stderr.txt"));
    // Refused before rendering: the partial image and its checkpoint are as they were.
    EXPECT_EQ(readText(path("out.partial.exr")), partial);
    EXPECT_TRUE(fs::exists(path("out.exr.checkpoint")));
}

TEST_F(Interrupt, ResumeWithoutACheckpointSaysSo) {
    EXPECT_EQ(run(args("none.exr", {"--resume", "--set", "render.spp=1"})), 1);
    EXPECT_NE(readText(path("stderr.txt")).find("none.exr.checkpoint"), std::string::npos) << readText(path("stderr.txt"));
    EXPECT_FALSE(fs::exists(path("none.exr")));
}

}  // namespace
}  // namespace penumbra
