// Preview writer and OCIO config tests. Expected 8-bit values are computed here from the sRGB
// formula (IEC 61966-2-1), independently of OpenColorIO, so a wrong transform in the config
// or the writer fails the test.
#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "image/builtin_ocio_config.h"
#include "image/preview.h"
#include "support/temp_folder.h"

namespace OCIO = OCIO_NAMESPACE;

namespace penumbra {
namespace {

using test::TempFolder;

double srgbEncode(double linear) {
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

int to8Bit(double v) { return int(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

// One row: 0.18 grey, black, white, and over-range 4.0 (must clip); colour channels differ so a
// channel swap shows; one value in the sRGB curve's linear segment.
const std::vector<Color> kLinear = {Color(0.18f), Color(0.f), Color(1.f), Color(4.f), Color(0.002f, 0.5f, 0.05f)};
const std::vector<float> kAlpha = {1.f, 0.f, 0.5f, 1.f, 0.25f};


Film makeFilm() {
    const int n = int(kLinear.size());
    Film film(n + 2, 3, PixelBounds{1, n + 1, 1, 2}, 0);  // a one-row crop
    for (int i = 0; i < n; ++i) {
        FilmPixel p;
        p.rgb = kLinear[size_t(i)];
        p.alpha = kAlpha[size_t(i)];
        film.set(i + 1, 1, p);
    }
    return film;
}

struct Image8 {
    OIIO::ImageSpec spec;
    std::string format;  // OIIO's format name, e.g. "png", "jpeg"
    std::vector<uint8_t> pixels;
    int at(int x, int c) const { return pixels[size_t(x * spec.nchannels + c)]; }
};

Image8 readImage(const std::string& path) {
    // Read the stored values as they are: OIIO would otherwise premultiply PNG's straight alpha.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path, &config);
    EXPECT_TRUE(in) << OIIO::geterror();
    if (!in) return {};
    Image8 img{in->spec(), in->format_name(), {}};
    img.pixels.resize(size_t(img.spec.width) * size_t(img.spec.height) * size_t(img.spec.nchannels));
    EXPECT_TRUE(in->read_image(0, 0, 0, img.spec.nchannels, OIIO::TypeDesc::UINT8, img.pixels.data()));
    return img;
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected penumbra::Error";
    return {};
}

// Sets or clears $OCIO for one test and restores the previous value.
class ScopedOcioEnv {
  public:
    explicit ScopedOcioEnv(const char* value) {
        if (const char* old = std::getenv("OCIO")) saved_ = old, hadValue_ = true;
        value ? ::setenv("OCIO", value, 1) : ::unsetenv("OCIO");
    }
    ~ScopedOcioEnv() { hadValue_ ? ::setenv("OCIO", saved_.c_str(), 1) : ::unsetenv("OCIO"); }

  private:
    std::string saved_;
    bool hadValue_ = false;
};

// A config that maps differently from the builtin one: display "Monitor", view "Gamma2"
// encoding with a pure 1/2 power.
constexpr const char* kOtherConfig = R"(ocio_profile_version: 2
roles:
  default: linear
  scene_linear: linear
  reference: linear
  data: raw
  color_picking: linear
file_rules:
  - !<Rule> {name: Default, colorspace: default}
displays:
  Monitor:
    - !<View> {name: Gamma2, colorspace: gamma2}
active_displays: []
active_views: []
colorspaces:
  - !<ColorSpace>
    name: linear
    isdata: false
  - !<ColorSpace>
    name: gamma2
    isdata: false
    from_scene_reference: !<ExponentTransform> {value: [2, 2, 2, 1], direction: inverse}
  - !<ColorSpace>
    name: raw
    isdata: true
)";

std::string writeOtherConfig(const TempFolder& folder) {
    const std::string path = folder.file("other.ocio");
    std::ofstream(path) << kOtherConfig;
    return path;
}

// A missing colour space reads as "<none>" instead of crashing the test binary.
std::string nameOf(const OCIO::ConstColorSpaceRcPtr& cs) { return cs ? cs->getName() : "<none>"; }

TEST(BuiltinOcioConfig, ParsesAndValidates) {
    std::istringstream text(builtinOcioConfig());
    OCIO::ConstConfigRcPtr config;
    ASSERT_NO_THROW(config = OCIO::Config::CreateFromStream(text));
    EXPECT_NO_THROW(config->validate());
    EXPECT_EQ(config->getMajorVersion(), 2u);
    EXPECT_EQ(nameOf(config->getColorSpace(OCIO::ROLE_SCENE_LINEAR)), "Linear Rec.709 (sRGB)");
    EXPECT_EQ(nameOf(config->getColorSpace(OCIO::ROLE_REFERENCE)), "Linear Rec.709 (sRGB)");
    EXPECT_EQ(nameOf(config->getColorSpace("lin_rec709")), "Linear Rec.709 (sRGB)");
    EXPECT_EQ(nameOf(config->getColorSpace(OCIO::ROLE_DATA)), "Raw");
    EXPECT_EQ(nameOf(config->getColorSpace(OCIO::ROLE_DEFAULT)), "Linear Rec.709 (sRGB)");
    EXPECT_EQ(nameOf(config->getColorSpace(OCIO::ROLE_COLOR_PICKING)), "sRGB - Display");
    const OCIO::ConstColorSpaceRcPtr raw = config->getColorSpace("Raw");
    ASSERT_TRUE(raw);
    EXPECT_TRUE(raw->isData());
    ASSERT_EQ(config->getNumDisplays(), 1);
    EXPECT_STREQ(config->getDefaultDisplay(), "sRGB");
    ASSERT_EQ(config->getNumViews("sRGB"), 2);
    EXPECT_STREQ(config->getView("sRGB", 0), "Standard");
    EXPECT_STREQ(config->getView("sRGB", 1), "Raw");
    EXPECT_STREQ(config->getDisplayViewColorSpaceName("sRGB", "Standard"), "sRGB - Display");
}

TEST(BuiltinOcioConfig, MatchesTheShippedFile) {
    // configure_file must not have altered the text (@VAR@ or ${VAR} substitution, escaping).
    std::ifstream file(std::string(PENUMBRA_SOURCE_DIR) + "/renderer/image/penumbra.ocio");
    ASSERT_TRUE(file);
    std::stringstream text;
    text << file.rdbuf();
    EXPECT_EQ(text.str(), builtinOcioConfig());
}

TEST(Preview, StandardViewIsSrgbEncodedAndClipped) {
    ScopedOcioEnv noEnv(nullptr);
    TempFolder folder;
    const std::string path = folder.file("preview.png");
    writePreview(path, makeFilm(), PreviewOptions{});
    const Image8 img = readImage(path);
    EXPECT_EQ(img.format, "png");
    ASSERT_EQ(img.spec.nchannels, 3);  // opaque: the film composited over black
    ASSERT_EQ(img.spec.width, int(kLinear.size()));
    ASSERT_EQ(img.spec.height, 1);
    EXPECT_EQ(img.at(0, 0), 118);  // the well-known sRGB value of 18% grey
    for (size_t i = 0; i < kLinear.size(); ++i) {
        SCOPED_TRACE("pixel " + std::to_string(i));
        for (int c = 0; c < 3; ++c) EXPECT_EQ(img.at(int(i), c), to8Bit(srgbEncode(kLinear[i][c]))) << "channel " << c;
    }
    EXPECT_EQ(img.at(3, 0), 255);
}

TEST(Preview, RawViewKeepsValues) {
    ScopedOcioEnv noEnv(nullptr);
    TempFolder folder;
    const std::string path = folder.file("raw.png");
    PreviewOptions opts;
    opts.view = "Raw";
    writePreview(path, makeFilm(), opts);
    const Image8 img = readImage(path);
    EXPECT_EQ(img.at(0, 0), 46);
    for (size_t i = 0; i < kLinear.size(); ++i)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(img.at(int(i), c), to8Bit(kLinear[i][c])) << i << "," << c;
}

TEST(Preview, JpegHasNoAlpha) {
    ScopedOcioEnv noEnv(nullptr);
    TempFolder folder;
    const std::string path = folder.file("preview.JPG");
    writePreview(path, makeFilm(), PreviewOptions{});
    const Image8 img = readImage(path);
    EXPECT_EQ(img.format, "jpeg");
    EXPECT_EQ(img.spec.nchannels, 3);
    EXPECT_EQ(folder.entries(), std::vector<std::string>{"preview.JPG"});
}

TEST(Preview, UnknownViewThrowsListingViews) {
    ScopedOcioEnv noEnv(nullptr);
    TempFolder folder;
    PreviewOptions opts;
    opts.view = "Filmic";
    const std::string msg = errorOf([&] { writePreview(folder.file("p.png"), makeFilm(), opts); });
    EXPECT_NE(msg.find("Filmic"), std::string::npos) << msg;
    EXPECT_NE(msg.find("Standard, Raw"), std::string::npos) << msg;
    EXPECT_TRUE(folder.entries().empty());
}

TEST(Preview, UnknownDisplayThrowsListingDisplays) {
    ScopedOcioEnv noEnv(nullptr);
    TempFolder folder;
    PreviewOptions opts;
    opts.display = "P3";
    const std::string msg = errorOf([&] { writePreview(folder.file("p.png"), makeFilm(), opts); });
    EXPECT_NE(msg.find("\"P3\""), std::string::npos) << msg;
    EXPECT_NE(msg.find("available: sRGB"), std::string::npos) << msg;
}

TEST(Preview, UnknownExtensionThrows) {
    TempFolder folder;
    const std::string msg = errorOf([&] { writePreview(folder.file("p.tga"), makeFilm(), PreviewOptions{}); });
    EXPECT_NE(msg.find(".png"), std::string::npos) << msg;
    EXPECT_TRUE(folder.entries().empty());
}

TEST(Preview, UnreadableConfigThrows) {
    TempFolder folder;
    PreviewOptions opts;
    opts.ocioConfigPath = folder.file("missing.ocio");
    const std::string msg = errorOf([&] { writePreview(folder.file("p.png"), makeFilm(), opts); });
    EXPECT_NE(msg.find("missing.ocio"), std::string::npos) << msg;
    EXPECT_EQ(folder.entries(), std::vector<std::string>{});
}

TEST(Preview, ExplicitConfigPathIsUsed) {
    ScopedOcioEnv noEnv(nullptr);
    TempFolder folder;
    PreviewOptions opts;
    opts.ocioConfigPath = writeOtherConfig(folder);
    opts.display = "Monitor";
    opts.view = "Gamma2";
    const std::string path = folder.file("p.png");
    writePreview(path, makeFilm(), opts);
    const Image8 img = readImage(path);
    EXPECT_EQ(img.at(0, 0), to8Bit(std::sqrt(0.18)));  // 108, not sRGB's 118
    EXPECT_EQ(img.at(4, 1), to8Bit(std::sqrt(0.5)));
}

TEST(Preview, OcioEnvironmentVariableIsUsed) {
    TempFolder folder;
    ScopedOcioEnv env(writeOtherConfig(folder).c_str());
    // The defaults (sRGB / Standard) do not exist in that config: proof it was loaded.
    const std::string msg = errorOf([&] { writePreview(folder.file("a.png"), makeFilm(), PreviewOptions{}); });
    EXPECT_NE(msg.find("Monitor"), std::string::npos) << msg;
    EXPECT_NE(msg.find("$OCIO"), std::string::npos) << msg;

    PreviewOptions opts;
    opts.display = "Monitor";
    opts.view = "Gamma2";
    const std::string path = folder.file("b.png");
    writePreview(path, makeFilm(), opts);
    EXPECT_EQ(readImage(path).at(0, 0), to8Bit(std::sqrt(0.18)));

    // An explicit path wins over $OCIO.
    PreviewOptions builtin;
    builtin.ocioConfigPath = folder.file("builtin.ocio");
    std::ofstream(builtin.ocioConfigPath) << builtinOcioConfig();
    writePreview(path, makeFilm(), builtin);
    EXPECT_EQ(readImage(path).at(0, 0), 118);
}

TEST(Preview, FailedRenameThrowsAndLeavesNoFile) {
    ScopedOcioEnv noEnv(nullptr);
    TempFolder folder;
    const std::string path = folder.file("taken.png");
    std::filesystem::create_directories(path + "/inside");
    EXPECT_THROW(writePreview(path, makeFilm(), PreviewOptions{}), Error);
    EXPECT_EQ(folder.entries(), std::vector<std::string>{"taken.png"});
}

TEST(Preview, ReplacesExistingFile) {
    ScopedOcioEnv noEnv(nullptr);
    TempFolder folder;
    const std::string path = folder.file("p.png");
    PreviewOptions raw;
    raw.view = "Raw";
    writePreview(path, makeFilm(), raw);
    writePreview(path, makeFilm(), PreviewOptions{});
    EXPECT_EQ(readImage(path).at(0, 0), 118);
    EXPECT_EQ(folder.entries(), std::vector<std::string>{"p.png"});
}

}  // namespace
}  // namespace penumbra
