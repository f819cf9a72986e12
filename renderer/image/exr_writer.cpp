// OpenEXR output through OpenImageIO; channel layout and conventions in exr_writer.h.
#include "image/exr_writer.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "image/atomic_file.h"

namespace penumbra {

namespace {

constexpr std::array<const char*, 10> kCompressions = {"none", "rle",  "zips", "zip",  "piz",
                                                       "pxr24", "b44", "b44a", "dwaa", "dwab"};

// Rec.709 primaries and D65 white as CIE xy (R, G, B, white): the EXR "chromaticities" layout.
constexpr float kRec709Chromaticities[8] = {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};

// Our Mat4 acts on column vectors (p' = M·p, translation in the last column); Imath, and so the
// EXR worldToCamera / worldToNDC attributes, act on row vectors (p' = p·M, translation in the
// last row). The same map is therefore the transpose, written row-major.
std::array<float, 16> toImathMatrix(const Mat4& m) {
    std::array<float, 16> out{};
    const Mat4 t = m.transposed();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out[size_t(r * 4 + c)] = t.m[size_t(r)][size_t(c)];
    return out;
}

// One output channel: its name, its file type and where each pixel's value comes from.
struct Channel {
    const char* name;
    OIIO::TypeDesc type;
    const float* data;  // data-window sized buffer start
    size_t stride;      // floats between consecutive pixels
};

std::vector<Channel> channelsOf(const Film& film, PixelFormat beautyFormat) {
    const OIIO::TypeDesc beauty = beautyFormat == PixelFormat::Float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF;
    // Color and Vec3 are plain float triples, so their buffers are read as strided floats.
    static_assert(sizeof(Color) == 3 * sizeof(float) && sizeof(Vec3) == 3 * sizeof(float));
    const float* rgb = &film.rgbBuffer()[0].r;
    std::vector<Channel> ch = {{"R", beauty, rgb + 0, 3},
                               {"G", beauty, rgb + 1, 3},
                               {"B", beauty, rgb + 2, 3},
                               {"A", beauty, film.alphaBuffer().data(), 1}};
    const AovSet aovs = film.aovs();
    // Depth stays float: half's 11-bit mantissa is too coarse for depth compositing.
    if (hasAov(aovs, Aov::Depth)) ch.push_back({"Z", OIIO::TypeDesc::FLOAT, film.depthBuffer().data(), 1});
    if (hasAov(aovs, Aov::Normal)) {
        const float* n = &film.normalBuffer()[0].x;
        ch.push_back({"N.X", OIIO::TypeDesc::HALF, n + 0, 3});
        ch.push_back({"N.Y", OIIO::TypeDesc::HALF, n + 1, 3});
        ch.push_back({"N.Z", OIIO::TypeDesc::HALF, n + 2, 3});
    }
    if (hasAov(aovs, Aov::Albedo)) {
        const float* a = &film.albedoBuffer()[0].r;
        ch.push_back({"albedo.R", OIIO::TypeDesc::HALF, a + 0, 3});
        ch.push_back({"albedo.G", OIIO::TypeDesc::HALF, a + 1, 3});
        ch.push_back({"albedo.B", OIIO::TypeDesc::HALF, a + 2, 3});
    }
    // Counts can exceed half's exact-integer range (2048), so float.
    if (hasAov(aovs, Aov::Samples)) ch.push_back({"samples.Y", OIIO::TypeDesc::FLOAT, film.samplesBuffer().data(), 1});
    if (hasAov(aovs, Aov::Spp)) ch.push_back({"spp.Y", OIIO::TypeDesc::FLOAT, film.sppBuffer().data(), 1});
    if (hasAov(aovs, Aov::Error)) ch.push_back({"error.Y", OIIO::TypeDesc::FLOAT, film.errorBuffer().data(), 1});
    return ch;
}

void checkCompression(const std::string& path, const std::string& name) {
    if (std::find(kCompressions.begin(), kCompressions.end(), name) == kCompressions.end())
        throw Error(path + ": unknown EXR compression \"" + name + "\" (allowed: " + exrCompressionNames() + ")");
}

OIIO::ImageSpec specFor(const Film& film, const std::vector<Channel>& channels, const ImageMetadata& meta,
                        const ExrOptions& options) {
    const PixelBounds& window = film.dataWindow();
    OIIO::ImageSpec spec(window.width(), window.height(), int(channels.size()), OIIO::TypeDesc::HALF);
    spec.x = window.x0;
    spec.y = window.y0;
    spec.full_x = 0;
    spec.full_y = 0;
    spec.full_width = film.fullWidth();
    spec.full_height = film.fullHeight();
    spec.channelnames.clear();
    spec.channelformats.clear();
    for (const Channel& c : channels) {
        spec.channelnames.emplace_back(c.name);
        spec.channelformats.push_back(c.type);
    }
    spec.alpha_channel = 3;
    spec.z_channel = hasAov(film.aovs(), Aov::Depth) ? 4 : -1;

    spec.attribute("compression", options.compression);
    spec.attribute("Software", meta.software);
    spec.attribute("penumbra:renderTime", float(meta.renderSeconds));
    spec.attribute("penumbra:spp", meta.spp);
    // EXR has no 64-bit integer attribute type; a decimal string keeps every seed exact.
    spec.attribute("penumbra:seed", std::to_string(meta.seed));
    spec.attribute("penumbra:scene", meta.sceneFile);
    const std::array<float, 16> worldToCamera = toImathMatrix(meta.worldToCamera);
    const std::array<float, 16> worldToNDC = toImathMatrix(meta.worldToNDC);
    spec.attribute("worldToCamera", OIIO::TypeMatrix44, worldToCamera.data());
    spec.attribute("worldToNDC", OIIO::TypeMatrix44, worldToNDC.data());
    // OIIO uses oiio:ColorSpace itself but does not store it in the EXR; the chromaticities
    // are the standard record, the penumbra: name the one our own tools match on.
    spec.attribute("oiio:ColorSpace", "lin_rec709");
    spec.attribute("penumbra:colorSpace", "lin_rec709");
    spec.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8), kRec709Chromaticities);
    return spec;
}

}  // namespace

const char* exrCompressionNames() { return "none, rle, zips, zip, piz, pxr24, b44, b44a, dwaa, dwab"; }

void writeExr(const std::string& path, const Film& film, const ImageMetadata& meta, const ExrOptions& options) {
    checkCompression(path, options.compression);
    const PixelBounds& window = film.dataWindow();
    if (window.width() <= 0 || window.height() <= 0) throw Error(path + ": the film's data window is empty");

    const std::vector<Channel> channels = channelsOf(film, options.beautyFormat);
    const OIIO::ImageSpec spec = specFor(film, channels, meta, options);

    // Interleave into one float buffer; OIIO converts each channel to its channelformats type.
    const size_t pixelCount = size_t(window.width()) * size_t(window.height());
    const size_t n = channels.size();
    std::vector<float> pixels(pixelCount * n);
    for (size_t c = 0; c < n; ++c)
        for (size_t i = 0; i < pixelCount; ++i) pixels[i * n + c] = channels[c].data[i * channels[c].stride];

    writeFileAtomically(path, [&](const std::string& tempPath) {
        std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(tempPath);
        if (!out) throw Error(path + ": cannot create an EXR writer: " + OIIO::geterror());
        if (!out->open(tempPath, spec)) throw Error(path + ": cannot open for writing: " + out->geterror());
        const bool written = out->write_image(OIIO::TypeDesc::FLOAT, pixels.data());
        const std::string writeError = written ? std::string() : out->geterror();
        // close() flushes the file; a failure there is as fatal as one while writing.
        const bool closed = out->close();
        if (!written) throw Error(path + ": cannot write pixels: " + writeError);
        if (!closed) throw Error(path + ": cannot finish the file: " + out->geterror());
    });
}

}  // namespace penumbra
