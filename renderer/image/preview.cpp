// 8-bit previews through an OpenColorIO display/view transform; conventions in preview.h.
#include "image/preview.h"

#include <OpenColorIO/OpenColorIO.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/file.h"
#include "image/atomic_file.h"
#include "image/builtin_ocio_config.h"
#include "image/jpeg_encoder.h"
#include "image/png_encoder.h"

namespace OCIO = OCIO_NAMESPACE;

namespace penumbra {

namespace {

// A config file read as every input file is (core/file.h: a FIFO, a directory or a device is
// refused without blocking, as OCIO's own open would not), then parsed with its folder as the
// working directory, as OCIO::Config::CreateFromFile would, for the LUTs it names.
OCIO::ConstConfigRcPtr configFromFile(const std::string& path) {
    std::istringstream text(readInputFile(path, "OCIO config"));
    OCIO::ConfigRcPtr config = OCIO::Config::CreateFromStream(text)->createEditableCopy();
    const std::string folder = std::filesystem::path(path).parent_path().string();
    config->setWorkingDir(folder.empty() ? "." : folder.c_str());
    return config;
}

// Returns the config and a phrase naming where it came from, for messages.
std::pair<OCIO::ConstConfigRcPtr, std::string> loadConfig(const PreviewOptions& opts) {
    std::string source;
    try {
        if (!opts.ocioConfigPath.empty()) {
            source = "OCIO config " + excerpt(opts.ocioConfigPath, 80);
            return {configFromFile(opts.ocioConfigPath), source};
        }
        const char* env = std::getenv("OCIO");
        if (env && *env) {
            source = "OCIO config " + excerpt(env, 80) + " (from $OCIO)";
            return {configFromFile(env), source};
        }
        source = "built-in OCIO config";
        std::istringstream text(builtinOcioConfig());
        return {OCIO::Config::CreateFromStream(text), source};
    } catch (const OCIO::Exception& e) {
        throw Error(source + ": cannot be read: " + excerpt(e.what(), 200));
    }
}

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out.empty() ? "none" : out;
}

// Checks display and view exist before asking OCIO for a processor, so the message can list
// the alternatives instead of OCIO's generic one.
void checkDisplayView(const OCIO::ConstConfigRcPtr& config, const std::string& source, const PreviewOptions& opts) {
    std::vector<std::string> displays;
    for (int i = 0; i < config->getNumDisplays(); ++i) displays.emplace_back(config->getDisplay(i));
    if (std::find(displays.begin(), displays.end(), opts.display) == displays.end())
        throw Error(source + ": unknown display \"" + excerpt(opts.display) + "\" (available: " + joined(displays) + ")");
    std::vector<std::string> views;
    for (int i = 0; i < config->getNumViews(opts.display.c_str()); ++i)
        views.emplace_back(config->getView(opts.display.c_str(), i));
    if (std::find(views.begin(), views.end(), opts.view) == views.end())
        throw Error(source + ": unknown view \"" + excerpt(opts.view) + "\" for display \"" + excerpt(opts.display) +
                    "\" (available: " + joined(views) + ")");
}

// Display-referred RGBA, data-window sized, interleaved, in place.
void applyDisplayView(std::vector<float>& rgba, int width, int height, const PreviewOptions& opts) {
    const auto [config, source] = loadConfig(opts);
    checkDisplayView(config, source, opts);
    try {
        OCIO::DisplayViewTransformRcPtr transform = OCIO::DisplayViewTransform::Create();
        transform->setSrc(OCIO::ROLE_SCENE_LINEAR);
        transform->setDisplay(opts.display.c_str());
        transform->setView(opts.view.c_str());
        OCIO::ConstCPUProcessorRcPtr cpu = config->getProcessor(transform)->getDefaultCPUProcessor();
        OCIO::PackedImageDesc image(rgba.data(), width, height, 4);
        cpu->apply(image);  // RGB only: OCIO passes alpha through
    } catch (const OCIO::Exception& e) {
        throw Error(source + ": display \"" + excerpt(opts.display) + "\", view \"" + excerpt(opts.view) + "\": " + e.what());
    }
}

// OpenImageIO's setting for our previews before; at 95 the 8-bit preview shows no artefacts.
constexpr int kJpegQuality = 95;

uint8_t quantise(float v) {
    // NaN compares false and so becomes 0, like a missing value.
    const float clipped = v > 0.f ? std::min(v, 1.f) : 0.f;
    return uint8_t(std::lround(clipped * 255.f));
}

// "png", "jpeg", or empty when the extension is not a preview format.
std::string previewFormat(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
    if (ext == ".png") return "png";
    if (ext == ".jpg" || ext == ".jpeg") return "jpeg";
    return "";
}

}  // namespace

void checkPreview(const std::string& path, const PreviewOptions& opts) {
    if (previewFormat(path).empty()) throw Error(excerpt(path, 80) + ": unknown preview format (allowed extensions: .png, .jpg, .jpeg)");
    const auto [config, source] = loadConfig(opts);
    checkDisplayView(config, source, opts);
}

void writePreview(const std::string& path, const Film& film, const PreviewOptions& opts, OutputStage* stage) {
    const std::string format = previewFormat(path);
    if (format.empty()) throw Error(excerpt(path, 80) + ": unknown preview format (allowed extensions: .png, .jpg, .jpeg)");
    const PixelBounds& window = film.dataWindow();
    if (window.width() <= 0 || window.height() <= 0) throw Error(excerpt(path, 80) + ": the film's data window is empty");

    const size_t pixelCount = size_t(window.width()) * size_t(window.height());
    std::vector<float> rgba(pixelCount * 4);
    for (size_t i = 0; i < pixelCount; ++i) {
        const Color& c = film.rgbBuffer()[i];
        rgba[i * 4 + 0] = c.r;
        rgba[i * 4 + 1] = c.g;
        rgba[i * 4 + 2] = c.b;
        rgba[i * 4 + 3] = 1.0f;
    }
    applyDisplayView(rgba, window.width(), window.height(), opts);

    std::vector<uint8_t> bytes(pixelCount * 3);
    for (size_t i = 0; i < pixelCount; ++i)
        for (size_t c = 0; c < 3; ++c) bytes[i * 3 + c] = quantise(rgba[i * 4 + c]);

    writeFileAtomically(path, [&](std::ofstream& out) {
        const std::vector<uint8_t> encoded = format == "jpeg"
                                                 ? encodeJpeg(window.width(), window.height(), bytes.data(), kJpegQuality)
                                                 : encodePng(window.width(), window.height(), bytes.data());
        out.write(reinterpret_cast<const char*>(encoded.data()), std::streamsize(encoded.size()));
    }, stage);
}

}  // namespace penumbra
