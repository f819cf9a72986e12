// "output": the files a render writes.
#include <algorithm>

#include "image/aov.h"
#include "image/exr_writer.h"
#include "core/error.h"
#include "scene/registry.h"
#include "scene/sections.h"

namespace penumbra {

const TypeSpec kOutputSpec{
    "section", "output", "files written",
    {Param::string("path").defaultIs("`<scene file stem>.exr`").means(
         "the EXR written (relative to the working directory); `-o` overrides"),
     Param::custom("aovs", "array of AOV names (below)").defaultIs("`[]`").means("extra channels, see below"),
     Param::string("preview").defaultIs("none").means(
         "a PNG or JPEG preview through OpenColorIO (`.png`, `.jpg`, `.jpeg`)"),
     Param::choice("format", {"half", "float"}).byDefault("half").means("pixel type of R, G, B, A"),
     Param::choice("parts", {"one", "per_aov"}).byDefault("one").means(
         "EXR parts: one for every channel, or the beauty (`rgba`) and one part per AOV, named as the AOV"),
     Param::choice("compression", exrCompressions())
         .byDefault("zip")
         .means("EXR compression (the first five are lossless)"),
     Param::string("display").byDefault("sRGB").means("OCIO display for the preview"),
     Param::string("view").byDefault("Standard").means(
         "OCIO view: `\"Standard\"` (sRGB transfer) or `\"Raw\"` in the shipped config")}};

void parseOutput(Params& output, OutputSettings& o, const std::string& sceneStem, const RenderSettings& render) {
    o.path = output.has("path") ? output.string("path") : sceneStem + ".exr";
    if (o.path.empty()) output.value("path")->fail("path must not be empty");
    o.preview = output.has("preview") ? output.string("preview") : std::string();
    // Longer names than file systems take (NAME_MAX 255 per component, PATH_MAX 4096) would only
    // fail at the end of the render, without the key.
    for (const auto& [key, p] : {std::pair<const char*, const std::string&>{"path", o.path}, {"preview", o.preview}}) {
        bool tooLong = p.size() >= 4096;
        for (size_t start = 0; start < p.size() && !tooLong;) {
            const size_t slash = std::min(p.find('/', start), p.size());
            tooLong = slash - start > 255;
            start = slash + 1;
        }
        if (tooLong && output.has(key))
            output.value(key)->fail("file name too long for file systems (255 bytes per name, 4096 in all)");
    }
    if (const auto v = output.value("aovs")) {
        const std::vector<std::string> names = aovNames();
        for (size_t i = 0; i < v->size(); ++i) {
            const JsonValue item = v->at(i);
            const std::string name = item.string();
            const auto it = std::find(names.begin(), names.end(), name);
            if (it == names.end()) {
                std::string list;
                for (const std::string& n : names) list += (list.empty() ? "\"" : ", \"") + n + "\"";
                item.fail("unknown value \"" + excerpt(name) + "\"" + didYouMean(name, names) + "; allowed: " + list);
            }
            const AovInfo& aov = aovTable()[size_t(it - names.begin())];
            // A round of a target_error render adds to the film's pixels; the layers hold per-sample averages
            // of the pixel loop's own (integrator/layers.h) that a round cannot add to.
            if (aov.layer && render.targetError > 0)
                item.fail("\"" + name + "\" is a compositing AOV, which render.target_error cannot render (its "
                          "rounds add to the pixels; the compositing layers cannot be added to); leave it out or "
                          "render a fixed render.spp");
            o.aovs |= uint32_t(aov.aov);
        }
    }
    o.exr.beautyFormat = output.choice("format") == "float" ? PixelFormat::Float : PixelFormat::Half;
    o.exr.compression = output.choice("compression");
    o.exr.multiPart = output.choice("parts") == "per_aov";
    o.display = output.string("display");
    o.view = output.string("view");
}

}  // namespace penumbra
