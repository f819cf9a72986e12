#include "app/output_check.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

#include "core/error.h"

namespace fs = std::filesystem;

namespace penumbra {

namespace {

// One name for a file whatever path reaches it: the canonical path of what exists of it.
std::string identity(const std::string& path) {
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
    return ec ? path : p.string();
}

bool endsWithExr(const std::string& path) {
    const std::string ext = fs::path(path).extension().string();
    std::string lower(ext.size(), '\0');
    std::transform(ext.begin(), ext.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return lower == ".exr";
}

}  // namespace

bool sameFile(const std::string& a, const std::string& b) { return identity(a) == identity(b); }

void checkOutputs(const LoadedScene& scene, const std::string& scenePath, const std::string& checkpointPath,
                  const std::string& partialPath, const Options& options, std::vector<std::string>& claimed) {
    const std::string& exr = scene.output.path;
    if (!endsWithExr(exr))
        throw Error(excerpt(exr, 100) + ": the image is written as OpenEXR and must be named .exr (-o, output.path); "
                                        "a PNG or JPEG preview is --preview / output.preview");
    struct Output {
        const char* what;
        std::string path;
        bool ofThisScene;  // else the run's, written once at the end
    };
    std::vector<Output> outputs = {
        {"the EXR", exr, true}, {"the checkpoint", checkpointPath, true}, {"the partial image", partialPath, true}};
    if (!scene.output.preview.empty()) outputs.push_back({"the preview", scene.output.preview, true});
    if (options.stats && !options.statsFile.empty() && options.statsFile != "-")
        outputs.push_back({"the --stats file", options.statsFile, false});
    if (!options.traceFile.empty()) outputs.push_back({"the --trace file", options.traceFile, false});

    std::vector<std::pair<std::string, std::string>> inputs = {{"the scene file", identity(scenePath)}};
    for (const std::string& f : scene.inputFiles) inputs.push_back({"a file the scene reads", identity(f)});

    for (size_t i = 0; i < outputs.size(); ++i) {
        const std::string name = excerpt(outputs[i].path, 100);
        const std::string id = identity(outputs[i].path);
        std::error_code ec;
        if (fs::is_directory(outputs[i].path, ec)) throw Error(name + ": " + outputs[i].what + " would replace a folder");
        for (size_t j = 0; j < i; ++j)
            if (identity(outputs[j].path) == id)
                throw Error(name + ": " + outputs[i].what + " and " + outputs[j].what + " are the same file");
        for (const auto& [what, input] : inputs)
            if (input == id) throw Error(name + ": " + outputs[i].what + " would overwrite " + what);
    }
    // The batch: a later scene must not replace another scene's image (the same scene twice
    // writes the same image twice, which loses nothing). Claims are "output\nscene" pairs.
    const std::string sceneId = identity(scenePath);
    for (const Output& o : outputs) {
        if (!o.ofThisScene) continue;
        const std::string id = identity(o.path) + "\n";
        for (const std::string& c : claimed)
            if (c.compare(0, id.size(), id) == 0 && c.substr(id.size()) != sceneId)
                throw Error(excerpt(o.path, 100) + ": " + o.what + " is an output of another scene rendered before in this run (" +
                            excerpt(c.substr(id.size()), 100) + ")");
    }
    for (const Output& o : outputs)
        if (o.ofThisScene) claimed.push_back(identity(o.path) + "\n" + sceneId);
}

}  // namespace penumbra
