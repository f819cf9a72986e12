// EXR input through OpenEXR's C++ API; see exr_reader.h.
#include "image/exr_reader.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfStdIO.h>
#include <OpenEXR/ImfVersion.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <fstream>
#include <memory>

#include "core/error.h"
#include "image/exr_layout.h"

namespace penumbra {

namespace {

// An opened file: the stream must outlive the InputFile reading from it.
struct OpenedExr {
    std::ifstream stream;
    std::unique_ptr<Imf::StdIFStream> exrStream;
    std::unique_ptr<Imf::InputFile> file;
};

// Opens `path` and checks it is one flat image; OpenEXR's own exceptions become Errors.
void open(const std::string& path, OpenedExr& exr) {
    exr.stream.open(path, std::ios::binary);
    if (!exr.stream) throw Error(path + ": cannot open: " + std::strerror(errno));
    try {
        exr.exrStream = std::make_unique<Imf::StdIFStream>(exr.stream, path.c_str());
        exr.file = std::make_unique<Imf::InputFile>(*exr.exrStream);
    } catch (const std::exception& e) {
        throw Error(path + ": not a readable EXR file: " + e.what());
    }
    if (Imf::isMultiPart(exr.file->version())) throw Error(path + ": holds several parts; penumbra merge takes one-part images");
    const Imf::Header& header = exr.file->header();
    if (Imf::isDeepData(header.hasType() ? header.type() : Imf::SCANLINEIMAGE) || Imf::isNonImage(exr.file->version()))
        throw Error(path + ": holds deep data; penumbra merge takes flat images");
}

}  // namespace

Imf::Header readExrHeader(const std::string& path) {
    OpenedExr exr;
    open(path, exr);
    return exr.file->header();
}

std::vector<ExrChannelPixels> readExrPixels(const std::string& path) {
    OpenedExr exr;
    open(path, exr);
    const Imf::Header& header = exr.file->header();
    const Imath::Box2i& window = header.dataWindow();
    const PixelBounds bounds = boundsOf(window);
    const size_t width = size_t(bounds.width()), count = width * size_t(bounds.height());

    std::vector<ExrChannelPixels> channels;
    for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
        const Imf::PixelType type = it.channel().type;
        if (type != Imf::HALF && type != Imf::FLOAT)
            throw Error(path + ": channel " + it.name() + " holds integers; penumbra merge takes half and float channels");
        if (it.channel().xSampling != 1 || it.channel().ySampling != 1)
            throw Error(path + ": channel " + it.name() + " is subsampled; penumbra merge takes full-resolution channels");
        channels.push_back({it.name(), type, std::vector<float>(count)});
    }
    // OpenEXR converts half to float while reading (exactly: every half is a float).
    Imf::FrameBuffer frameBuffer;
    for (ExrChannelPixels& c : channels)
        frameBuffer.insert(c.name.c_str(), Imf::Slice::Make(Imf::FLOAT, c.values.data(), window, sizeof(float),
                                                            sizeof(float) * width));
    try {
        exr.file->setFrameBuffer(frameBuffer);
        exr.file->readPixels(window.min.y, window.max.y);
    } catch (const std::exception& e) {
        throw Error(path + ": cannot read its pixels: " + e.what());
    }
    return channels;
}

}  // namespace penumbra
