// EXR writer tests: everything is checked by reading the file back with OpenImageIO, so the
// tests see what a compositor would see (channel layout, types, windows, header attributes).
#include <OpenImageIO/half.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "image/exr_writer.h"
#include "support/temp_folder.h"

namespace penumbra {
namespace {

using test::TempFolder;

constexpr int kFullWidth = 9, kFullHeight = 7;
const PixelBounds kCrop{2, 7, 1, 5};  // 5 × 4 pixels, off the origin on both axes

// Distinct, non-round values per channel and pixel, so a swapped channel or an off-by-one
// window shows up. Depth is +inf at one pixel ("nothing hit").
FilmPixel pixelAt(int x, int y, float scale = 1.f) {
    FilmPixel p;
    p.rgb = Color(0.1f * x + 0.013f, 0.25f * y + 0.007f, 1.5f * (x + y) + 0.333f) * scale;
    p.alpha = 0.125f * float((x + y) % 9);
    p.depth = (x == 3 && y == 2) ? std::numeric_limits<float>::infinity() : 10.f * x + 0.1234567f * y;
    p.normal = Vec3(-0.3f * x, 0.2f * y, 0.7071f);
    p.albedo = Color(0.05f * x, 0.9f - 0.1f * y, 0.618f);
    p.samples = 1000.f * x + y + 0.25f;  // beyond half's exact integers on purpose
    return p;
}

Film makeFilm(AovSet aovs, const PixelBounds& window = kCrop, float scale = 1.f) {
    Film film(kFullWidth, kFullHeight, window, aovs);
    for (int y = window.y0; y < window.y1; ++y)
        for (int x = window.x0; x < window.x1; ++x) film.set(x, y, pixelAt(x, y, scale));
    return film;
}

constexpr AovSet kAllAovs =
    uint32_t(Aov::Depth) | uint32_t(Aov::Normal) | uint32_t(Aov::Albedo) | uint32_t(Aov::Samples);

Mat4 testMatrix(float base) {
    Mat4 m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m.m[size_t(r)][size_t(c)] = base + 1.5f * r - 0.25f * c * c + 0.01f * r * c;
    return m;
}

ImageMetadata testMetadata() {
    ImageMetadata meta;
    meta.software = "Penumbra 0.1.0";
    meta.renderSeconds = 12.75;
    meta.spp = 64;
    meta.seed = 18446744073709551557ull;  // above 2^63: must not pass through int64 or double
    meta.worldToCamera = testMatrix(1.f);
    meta.worldToNDC = testMatrix(-3.f);
    meta.sceneFile = "scenes/cornell.json";
    return meta;
}

struct ReadBack {
    OIIO::ImageSpec spec;
    std::vector<float> pixels;  // interleaved, data window
};

ReadBack readBack(const std::string& path) {
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in) << OIIO::geterror();
    if (!in) return {};
    ReadBack r{in->spec(), {}};
    r.pixels.resize(size_t(r.spec.width) * size_t(r.spec.height) * size_t(r.spec.nchannels));
    EXPECT_TRUE(in->read_image(0, 0, 0, r.spec.nchannels, OIIO::TypeDesc::FLOAT, r.pixels.data())) << in->geterror();
    in->close();
    return r;
}

float asHalf(float v) { return float(half(v)); }

// The value a channel of `spec` holds at full-image pixel (x, y).
float channelValue(const ReadBack& r, const std::string& name, int x, int y) {
    const int c = r.spec.channelindex(name);
    EXPECT_GE(c, 0) << name;
    const size_t i = size_t(y - r.spec.y) * size_t(r.spec.width) + size_t(x - r.spec.x);
    return r.pixels[i * size_t(r.spec.nchannels) + size_t(c)];
}

std::vector<std::string> typeNames(const OIIO::ImageSpec& spec) {
    std::vector<std::string> names;
    for (int c = 0; c < spec.nchannels; ++c) names.emplace_back(spec.channelformat(c).c_str());
    return names;
}

TEST(Exr, RoundTripsChannelsWindowsAndPixels) {
    TempFolder folder;
    const std::string path = folder.file("beauty.exr");
    writeExr(path, makeFilm(kAllAovs), testMetadata(), ExrOptions{});
    const ReadBack r = readBack(path);

    const std::vector<std::string> expectedNames = {"R",   "G",   "B",        "A",        "Z",        "N.X",
                                                    "N.Y", "N.Z", "albedo.R", "albedo.G", "albedo.B", "samples.Y"};
    EXPECT_EQ(r.spec.channelnames, expectedNames);
    const std::vector<std::string> expectedTypes = {"half", "half", "half", "half", "float", "half",
                                                    "half", "half", "half", "half", "half",  "float"};
    EXPECT_EQ(typeNames(r.spec), expectedTypes);

    EXPECT_EQ(r.spec.full_x, 0);
    EXPECT_EQ(r.spec.full_y, 0);
    EXPECT_EQ(r.spec.full_width, kFullWidth);
    EXPECT_EQ(r.spec.full_height, kFullHeight);
    EXPECT_EQ(r.spec.x, kCrop.x0);
    EXPECT_EQ(r.spec.y, kCrop.y0);
    EXPECT_EQ(r.spec.width, kCrop.width());
    EXPECT_EQ(r.spec.height, kCrop.height());

    for (int y = kCrop.y0; y < kCrop.y1; ++y) {
        for (int x = kCrop.x0; x < kCrop.x1; ++x) {
            SCOPED_TRACE("pixel " + std::to_string(x) + "," + std::to_string(y));
            const FilmPixel p = pixelAt(x, y);
            EXPECT_EQ(channelValue(r, "R", x, y), asHalf(p.rgb.r));
            EXPECT_EQ(channelValue(r, "G", x, y), asHalf(p.rgb.g));
            EXPECT_EQ(channelValue(r, "B", x, y), asHalf(p.rgb.b));
            EXPECT_EQ(channelValue(r, "A", x, y), asHalf(p.alpha));
            EXPECT_EQ(channelValue(r, "Z", x, y), p.depth);  // float: exact, +inf included
            EXPECT_EQ(channelValue(r, "N.X", x, y), asHalf(p.normal.x));
            EXPECT_EQ(channelValue(r, "N.Y", x, y), asHalf(p.normal.y));
            EXPECT_EQ(channelValue(r, "N.Z", x, y), asHalf(p.normal.z));
            EXPECT_EQ(channelValue(r, "albedo.R", x, y), asHalf(p.albedo.r));
            EXPECT_EQ(channelValue(r, "albedo.G", x, y), asHalf(p.albedo.g));
            EXPECT_EQ(channelValue(r, "albedo.B", x, y), asHalf(p.albedo.b));
            EXPECT_EQ(channelValue(r, "samples.Y", x, y), p.samples);
        }
    }
    EXPECT_TRUE(std::isinf(channelValue(r, "Z", 3, 2)));
}

TEST(Exr, WritesMetadata) {
    TempFolder folder;
    const std::string path = folder.file("meta.exr");
    const ImageMetadata meta = testMetadata();
    ExrOptions options;
    options.compression = "piz";
    writeExr(path, makeFilm(0), meta, options);
    const OIIO::ImageSpec spec = readBack(path).spec;

    EXPECT_EQ(spec.get_string_attribute("compression"), "piz");
    EXPECT_EQ(spec.get_string_attribute("Software"), meta.software);
    EXPECT_FLOAT_EQ(spec.get_float_attribute("penumbra:renderTime"), 12.75f);
    EXPECT_EQ(spec.get_int_attribute("penumbra:spp"), 64);
    EXPECT_EQ(spec.get_string_attribute("penumbra:seed"), "18446744073709551557");
    EXPECT_EQ(spec.get_string_attribute("penumbra:scene"), meta.sceneFile);
    EXPECT_EQ(spec.get_string_attribute("penumbra:colorSpace"), "lin_rec709");

    // Imath acts on row vectors, so the file must hold the transpose of our column-vector Mat4.
    const std::pair<const char*, Mat4> matrices[] = {{"worldToCamera", meta.worldToCamera},
                                                    {"worldToNDC", meta.worldToNDC}};
    for (const auto& [name, mat] : matrices) {
        SCOPED_TRACE(name);
        const OIIO::ParamValue* attr = spec.find_attribute(name);
        ASSERT_NE(attr, nullptr);
        EXPECT_EQ(attr->type(), OIIO::TypeMatrix44);
        const float* got = static_cast<const float*>(attr->data());
        const Mat4 expected = mat.transposed();
        for (int row = 0; row < 4; ++row)
            for (int col = 0; col < 4; ++col) EXPECT_EQ(got[row * 4 + col], expected.m[size_t(row)][size_t(col)]);
    }

    const OIIO::ParamValue* chroma = spec.find_attribute("chromaticities");
    ASSERT_NE(chroma, nullptr);
    ASSERT_EQ(chroma->type(), OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8));
    const float expectedChroma[8] = {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};
    const float* got = static_cast<const float*>(chroma->data());
    for (int i = 0; i < 8; ++i) EXPECT_EQ(got[i], expectedChroma[i]) << i;
}

TEST(Exr, FloatOptionGivesFloatBeauty) {
    TempFolder folder;
    const std::string path = folder.file("float.exr");
    ExrOptions options;
    options.beautyFormat = PixelFormat::Float;
    writeExr(path, makeFilm(uint32_t(Aov::Normal)), testMetadata(), options);
    const ReadBack r = readBack(path);
    const std::vector<std::string> names = {"R", "G", "B", "A", "N.X", "N.Y", "N.Z"};
    EXPECT_EQ(r.spec.channelnames, names);
    const std::vector<std::string> types = {"float", "float", "float", "float", "half", "half", "half"};
    EXPECT_EQ(typeNames(r.spec), types);
    const FilmPixel p = pixelAt(4, 3);
    EXPECT_EQ(channelValue(r, "R", 4, 3), p.rgb.r);
    EXPECT_EQ(channelValue(r, "B", 4, 3), p.rgb.b);
    EXPECT_EQ(channelValue(r, "A", 4, 3), p.alpha);
}

TEST(Exr, NoAovsGivesExactlyRgba) {
    TempFolder folder;
    const std::string path = folder.file("plain.exr");
    writeExr(path, makeFilm(0, PixelBounds{0, kFullWidth, 0, kFullHeight}), testMetadata(), ExrOptions{});
    const ReadBack r = readBack(path);
    const std::vector<std::string> names = {"R", "G", "B", "A"};
    EXPECT_EQ(r.spec.channelnames, names);
    EXPECT_EQ(r.spec.x, 0);
    EXPECT_EQ(r.spec.y, 0);
    EXPECT_EQ(r.spec.width, kFullWidth);
    EXPECT_EQ(r.spec.height, kFullHeight);
    EXPECT_EQ(r.spec.get_string_attribute("compression"), "zip");  // the default
}

TEST(Exr, EveryAllowedCompressionWrites) {
    TempFolder folder;
    for (const char* name : {"none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab"}) {
        SCOPED_TRACE(name);
        ExrOptions options;
        options.compression = name;
        const std::string path = folder.file(std::string(name) + ".exr");
        EXPECT_NO_THROW(writeExr(path, makeFilm(kAllAovs), testMetadata(), options));
        const OIIO::ImageSpec spec = readBack(path).spec;
        EXPECT_EQ(spec.get_string_attribute("compression"), name);
        // The lossy DWA modes record their quantisation level (OpenEXR's default, 45).
        const bool dwa = std::string(name).rfind("dwa", 0) == 0;
        EXPECT_EQ(spec.get_float_attribute("openexr:dwaCompressionLevel", -1.f), dwa ? 45.f : -1.f);
    }
}

TEST(Exr, UnknownCompressionThrowsListingAllowed) {
    TempFolder folder;
    const std::string path = folder.file("bad.exr");
    ExrOptions options;
    options.compression = "lzma";
    try {
        writeExr(path, makeFilm(0), testMetadata(), options);
        FAIL() << "expected penumbra::Error";
    } catch (const Error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("lzma"), std::string::npos) << msg;
        for (const char* name : {"none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab"})
            EXPECT_NE(msg.find(name), std::string::npos) << name << " missing from: " << msg;
    }
    EXPECT_TRUE(folder.entries().empty());
}

TEST(Exr, ReplacesExistingFileAndLeavesNoTemp) {
    TempFolder folder;
    const std::string path = folder.file("frame.exr");
    writeExr(path, makeFilm(0), testMetadata(), ExrOptions{});
    writeExr(path, makeFilm(0, kCrop, 2.f), testMetadata(), ExrOptions{});
    const ReadBack r = readBack(path);
    EXPECT_EQ(channelValue(r, "R", 4, 3), asHalf(pixelAt(4, 3, 2.f).rgb.r));
    EXPECT_EQ(folder.entries(), std::vector<std::string>{"frame.exr"});
}

TEST(Exr, CreatesMissingFolders) {
    TempFolder folder;
    const std::string path = folder.file("a/b/c.exr");
    writeExr(path, makeFilm(0), testMetadata(), ExrOptions{});
    EXPECT_TRUE(std::filesystem::is_regular_file(path));
    EXPECT_EQ(folder.entries(folder.path() / "a" / "b"), std::vector<std::string>{"c.exr"});
}

TEST(Exr, FailedRenameThrowsAndLeavesNoFile) {
    // A non-empty folder where the file should go: the pixels can be written to the temp
    // file, but the final rename must fail.
    TempFolder folder;
    const std::string path = folder.file("taken.exr");
    std::filesystem::create_directories(path + "/inside");
    try {
        writeExr(path, makeFilm(kAllAovs), testMetadata(), ExrOptions{});
        FAIL() << "expected penumbra::Error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_EQ(folder.entries(), std::vector<std::string>{"taken.exr"});
    EXPECT_TRUE(std::filesystem::is_directory(path));
}

TEST(Exr, ParentIsAFileThrows) {
    TempFolder folder;
    { std::ofstream(folder.file("blocker")) << "not a folder"; }
    const std::string path = folder.file("blocker/out.exr");
    EXPECT_THROW(writeExr(path, makeFilm(0), testMetadata(), ExrOptions{}), Error);
    EXPECT_EQ(folder.entries(), std::vector<std::string>{"blocker"});
}

TEST(Exr, UnwritableFolderThrowsAndLeavesNoFile) {
    if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
    TempFolder folder;
    const std::filesystem::path locked = folder.path() / "locked";
    std::filesystem::create_directories(locked);
    std::filesystem::permissions(locked, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    const std::string path = (locked / "out.exr").string();
    try {
        writeExr(path, makeFilm(0), testMetadata(), ExrOptions{});
        FAIL() << "expected penumbra::Error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_TRUE(folder.entries(locked).empty());
    std::filesystem::permissions(locked, std::filesystem::perms::owner_all);
}

}  // namespace
}  // namespace penumbra
