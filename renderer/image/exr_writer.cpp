// OpenEXR output through OpenEXR's C++ API; channel layout and conventions in exr_writer.h.
#include "image/exr_writer.h"

#include <OpenEXR/ImfBoxAttribute.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMultiPartOutputFile.h>
#include <OpenEXR/ImfOutputPart.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStdIO.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfVecAttribute.h>
#include <OpenEXR/ImfThreading.h>
#include <Imath/half.h>

#include <algorithm>
#include <array>
#include <cinttypes>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/parallel.h"
#include "image/aov.h"
#include "image/atomic_file.h"
#include "image/cryptomatte.h"
#include "image/exr_layout.h"

namespace penumbra {

namespace {

// The names ExrOptions::compression accepts, in the order messages and the manual list them.
constexpr std::array<std::pair<const char*, Imf::Compression>, 10> kCompressions = {{
    {"none", Imf::NO_COMPRESSION},
    {"rle", Imf::RLE_COMPRESSION},
    {"zips", Imf::ZIPS_COMPRESSION},
    {"zip", Imf::ZIP_COMPRESSION},
    {"piz", Imf::PIZ_COMPRESSION},
    {"pxr24", Imf::PXR24_COMPRESSION},
    {"b44", Imf::B44_COMPRESSION},
    {"b44a", Imf::B44A_COMPRESSION},
    {"dwaa", Imf::DWAA_COMPRESSION},
    {"dwab", Imf::DWAB_COMPRESSION},
}};

Imf::Compression compressionNamed(const std::string& path, const std::string& name) {
    const auto it = std::find_if(kCompressions.begin(), kCompressions.end(),
                                 [&](const auto& entry) { return name == entry.first; });
    if (it == kCompressions.end())
        throw Error(excerpt(path, 100) + ": unknown EXR compression \"" + excerpt(name) + "\" (allowed: " + exrCompressionNames() + ")");
    return it->second;
}

// Rec.709 primaries and D65 white as CIE xy.
const Imf::Chromaticities kRec709(Imath::V2f(0.64f, 0.33f), Imath::V2f(0.30f, 0.60f), Imath::V2f(0.15f, 0.06f),
                                  Imath::V2f(0.3127f, 0.3290f));

// Our Mat4 acts on column vectors (p' = M·p, translation in the last column); Imath, and so the
// EXR worldToCamera / worldToNDC attributes, act on row vectors (p' = p·M, translation in the
// last row). The same map is therefore the transpose.
Imath::M44f toImathMatrix(const Mat4& m) {
    Imath::M44f out;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out[r][c] = m.m[size_t(c)][size_t(r)];
    return out;
}

// The EXR capDate: local time, "YYYY:MM:DD hh:mm:ss" (what OpenImageIO wrote as DateTime).
std::string captureDate() {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    char text[20];
    std::strftime(text, sizeof(text), "%Y:%m:%d %H:%M:%S", &local);
    return text;
}

// The film's channels: names, types in the file and where their values are in the film; and
// the part of a multi-part file each goes to (`part`: 0 the beauty, then one per AOV).
std::vector<ExrChannelSource> channelsOf(const Film& film, PixelFormat beautyFormat, std::vector<size_t>& partOf) {
    const Imf::PixelType beauty = beautyFormat == PixelFormat::Float ? Imf::FLOAT : Imf::HALF;
    const float* rgb = &film.rgbBuffer()[0].r;
    std::vector<ExrChannelSource> ch = {{"R", beauty, rgb + 0, 3},
                               {"G", beauty, rgb + 1, 3},
                               {"B", beauty, rgb + 2, 3},
                               {"A", beauty, film.alphaBuffer().data(), 1}};
    partOf.assign(4, 0);
    size_t part = 0;
    for (const AovInfo& aov : aovTable()) {
        if (!hasAov(film.aovs(), aov.aov)) continue;
        ++part;
        const int groups = aov.perLightGroup ? int(film.lightGroups().size()) : 1;
        for (int g = 0; g < groups; ++g) {
            const FilmChannels data = film.channels(aov.aov, g);
            const std::string group = aov.perLightGroup ? film.lightGroups()[size_t(g)] : std::string();
            for (size_t c = 0; c < aov.channels.size(); ++c) {
                ch.push_back({aovChannelName(aov, c, group), aov.type == ChannelType::Float ? Imf::FLOAT : Imf::HALF,
                              data.first + c, data.stride});
                partOf.push_back(part);
            }
        }
    }
    return ch;
}

// The part names of a multi-part file, indexed as channelsOf's parts.
std::vector<std::string> partNames(const Film& film) {
    std::vector<std::string> names = {"rgba"};
    for (const AovInfo& aov : aovTable())
        if (hasAov(film.aovs(), aov.aov)) names.push_back(aov.name);
    return names;
}

std::string hex16(uint64_t value) {
    char text[17];
    std::snprintf(text, sizeof text, "%016" PRIx64, value);
    return text;
}

Imf::Header headerFor(const Film& film, const std::vector<ExrChannelSource>& channels, const ImageMetadata& meta,
                      Imf::Compression compression) {
    const Imath::Box2i display(Imath::V2i(0, 0), Imath::V2i(film.fullWidth() - 1, film.fullHeight() - 1));
    // Square pixels, the default screen window (centre 0,0, width 1), top row first.
    Imf::Header header(display, boxOf(film.dataWindow()), 1.f, Imath::V2f(0.f, 0.f), 1.f, Imf::INCREASING_Y, compression);
    for (const ExrChannelSource& c : channels) header.channels().insert(c.name, Imf::Channel(c.fileType));

    // "Software" is the name OpenImageIO wrote (and reads back as its standard metadata).
    header.insert("Software", Imf::StringAttribute(meta.software));
    header.insert("penumbra:renderTime", Imf::FloatAttribute(float(meta.renderSeconds)));
    header.insert("penumbra:spp", Imf::IntAttribute(meta.spp));
    // EXR has no 64-bit integer attribute type; a decimal string keeps every seed exact.
    header.insert("penumbra:seed", Imf::StringAttribute(std::to_string(meta.seed)));
    header.insert("penumbra:scene", Imf::StringAttribute(meta.sceneFile));
    // Which part of which image this is, for penumbra merge (exr_layout.h).
    header.insert(kSceneHashAttribute, Imf::StringAttribute(hex16(meta.sceneHash)));
    header.insert(kSampleRangeAttribute, Imf::V2iAttribute(Imath::V2i(meta.sampleBegin, meta.sampleEnd)));
    if (meta.tile.count > 0) {
        header.insert(kTileAttribute, Imf::V2iAttribute(Imath::V2i(meta.tile.index, meta.tile.count)));
        header.insert(kTiledWindowAttribute, Imf::Box2iAttribute(boxOf(meta.tile.window)));
    }
    if (meta.targetError > 0) {
        header.insert("penumbra:targetError", Imf::DoubleAttribute(meta.targetError));
        header.insert("penumbra:estimatedRelMSE", Imf::DoubleAttribute(meta.estimatedRelMse));
    }
    // The chromaticities are the standard record, the penumbra: name the one our tools match on.
    header.insert("penumbra:colorSpace", Imf::StringAttribute("lin_rec709"));
    Imf::addChromaticities(header, kRec709);
    Imf::addWorldToCamera(header, toImathMatrix(meta.worldToCamera));
    Imf::addWorldToNDC(header, toImathMatrix(meta.worldToNDC));
    Imf::addCapDate(header, captureDate());
    if (meta.tilesTotal > 0) {
        header.insert("penumbra:tileSize", Imf::IntAttribute(meta.tileSize));
        header.insert("penumbra:tilesTotal", Imf::IntAttribute(int(meta.tilesTotal)));
        header.insert("penumbra:tilesDoneCount", Imf::IntAttribute(int(meta.tilesDoneCount)));
        header.insert("penumbra:partial", Imf::IntAttribute(meta.tilesDoneCount < meta.tilesTotal ? 1 : 0));
        if (meta.tilesDoneCount < meta.tilesTotal) {
            header.insert("penumbra:tilesDone", Imf::StringAttribute(meta.tilesDone));
            header.insert("penumbra:progress", Imf::FloatAttribute(float(double(meta.tilesDoneCount) / double(meta.tilesTotal))));
        }
        if (!meta.interruptedBy.empty()) header.insert("penumbra:interruptedBy", Imf::StringAttribute(meta.interruptedBy));
    }
    // The DWA quantisation level is a header field OpenEXR uses but does not store; recorded,
    // as OpenImageIO did, so a reader can tell how lossy the file is.
    if (compression == Imf::DWAA_COMPRESSION || compression == Imf::DWAB_COMPRESSION)
        header.insert("dwaCompressionLevel", Imf::FloatAttribute(header.dwaCompressionLevel()));
    for (const CryptomatteLayer& layer : meta.cryptomatte) {
        const std::string prefix = "cryptomatte/" + cryptomatteKey(layer.name) + "/";
        header.insert(prefix + "name", Imf::StringAttribute(layer.name));
        header.insert(prefix + "hash", Imf::StringAttribute("MurmurHash3_32"));
        header.insert(prefix + "conversion", Imf::StringAttribute("uint32_to_float32"));
        header.insert(prefix + "manifest", Imf::StringAttribute(cryptomatteManifest(layer.names)));
    }
    return header;
}

// The pixels as OpenEXR reads them. OutputFile does not convert pixel types, so each half
// channel is rounded (to nearest even, as Imath's half does) into a planar buffer of its own —
// a finite value beyond half's range clamped to ±65504, the largest half, not made infinite;
// float channels are read straight from the film's buffers.
struct FilePixels {
    Imf::FrameBuffer frameBuffer;
    std::vector<std::vector<half>> halves;  // the buffers frameBuffer's half slices point into
};

FilePixels filePixelsOf(const Imath::Box2i& window, const std::vector<ExrChannelSource>& channels) {
    FilePixels pixels;
    pixels.halves.reserve(channels.size());
    const size_t width = size_t(window.max.x - window.min.x + 1);
    const size_t count = width * size_t(window.max.y - window.min.y + 1);
    for (const ExrChannelSource& c : channels) {
        if (c.fileType == Imf::FLOAT) {
            const size_t xStride = c.stride * sizeof(float);
            pixels.frameBuffer.insert(c.name.c_str(), Imf::Slice::Make(Imf::FLOAT, c.data, window, xStride, xStride * width));
            continue;
        }
        std::vector<half>& converted = pixels.halves.emplace_back(count);
        for (size_t i = 0; i < count; ++i) converted[i] = half(std::clamp(c.data[i * c.stride], -float(HALF_MAX), float(HALF_MAX)));
        pixels.frameBuffer.insert(c.name.c_str(), Imf::Slice::Make(Imf::HALF, converted.data(), window));
    }
    return pixels;
}

// Compressing the line blocks is most of a write; OpenEXR does it on a pool of its own threads
// when it has one (the file's bytes are the same). As many as the render may use; 0 is none.
int exrThreads() {
    const int threads = parallelWorkers() > 1 ? parallelWorkers() : 0;
    if (Imf::globalThreadCount() != threads) Imf::setGlobalThreadCount(threads);
    return threads;
}

// One part per layer: the beauty ("rgba"), then each AOV in a part named as the AOV, every part
// with the same header attributes (OpenEXR requires the display window and the like to agree).
void writeMultiPart(const std::string& path, const Film& film, const std::vector<ExrChannelSource>& channels,
                    const std::vector<size_t>& partOf, const ImageMetadata& meta, Imf::Compression compression,
                    OutputStage* stage) {
    const std::vector<std::string> names = partNames(film);
    std::vector<Imf::Header> headers;
    std::vector<FilePixels> pixels;
    for (size_t part = 0; part < names.size(); ++part) {
        std::vector<ExrChannelSource> own;
        for (size_t c = 0; c < channels.size(); ++c)
            if (partOf[c] == part) own.push_back(channels[c]);
        Imf::Header header = headerFor(film, own, meta, compression);
        header.setName(names[part]);
        header.setType(Imf::SCANLINEIMAGE);
        headers.push_back(header);
        pixels.push_back(filePixelsOf(header.dataWindow(), own));
    }
    writeFileAtomically(path, [&](std::ofstream& out) {
        Imf::StdOFStream exrOut(out, path.c_str());
        Imf::MultiPartOutputFile file(exrOut, headers.data(), int(headers.size()));
        for (size_t part = 0; part < headers.size(); ++part) {
            Imf::OutputPart output(file, int(part));
            output.setFrameBuffer(pixels[part].frameBuffer);
            output.writePixels(film.dataWindow().height());
        }
    }, stage);
}

}  // namespace

const char* exrCompressionNames() {
    static const std::string names = [] {
        std::string out;
        for (const auto& entry : kCompressions) out += (out.empty() ? "" : ", ") + std::string(entry.first);
        return out;
    }();
    return names.c_str();
}

std::vector<std::string> exrCompressions() {
    std::vector<std::string> names;
    for (const auto& entry : kCompressions) names.push_back(entry.first);
    return names;
}

void writeExr(const std::string& path, const Film& film, const ImageMetadata& meta, const ExrOptions& options,
              OutputStage* stage) {
    const Imf::Compression compression = compressionNamed(path, options.compression);
    const PixelBounds& window = film.dataWindow();
    if (window.width() <= 0 || window.height() <= 0) throw Error(excerpt(path, 100) + ": the film's data window is empty");

    std::vector<size_t> partOf;
    const std::vector<ExrChannelSource> channels = channelsOf(film, options.beautyFormat, partOf);
    if (options.multiPart) return writeMultiPart(path, film, channels, partOf, meta, compression, stage);
    writeExrFile(path, headerFor(film, channels, meta, compression), channels, stage);
}

void writeExrFile(const std::string& path, const Imf::Header& header, const std::vector<ExrChannelSource>& channels,
                  OutputStage* stage) {
    const Imath::Box2i& window = header.dataWindow();
    const FilePixels pixels = filePixelsOf(window, channels);
    writeFileAtomically(path, [&](std::ofstream& out) {
        // OutputFile writes the line offset table in its destructor, which swallows errors; a
        // failed write still leaves `out` failed, and the stage checks that (and flush, close, fsync).
        Imf::StdOFStream exrOut(out, path.c_str());
        Imf::OutputFile file(exrOut, header, exrThreads());
        file.setFrameBuffer(pixels.frameBuffer);
        file.writePixels(window.max.y - window.min.y + 1);
    }, stage);
}

}  // namespace penumbra
