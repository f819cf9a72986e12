#include "scene/loader.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "scene/json_document.h"
#include "scene/registry.h"
#include "scene/sections.h"

namespace penumbra {

const TypeSpec kSceneSpec{
    "section", "scene", "the top level of a scene file",
    {Param::integer("version").within(1, 1000).byDefault(1).means("scene format version; only 1 exists"),
     Param::object("film", "film").defaultIs("see below").means("image size and crop"),
     Param::object("camera", "camera").defaultIs("see below").means("pinhole camera"),
     Param::object("render", "render").defaultIs("see below").means("sampling settings"),
     Param::object("output", "output").defaultIs("see below").means("files written"),
     Param::custom("materials", "object: name → material").defaultIs("`{}`").means("named materials objects refer to"),
     Param::custom("lights", "array of lights").defaultIs("`[]`").means("emitters"),
     Param::custom("objects", "array of objects").defaultIs("`[]`").means("geometry")}};

namespace {

// The entry's parser from its "type", with an error listing the table's types.
template <typename Parser>
const TypeEntry<Parser>& lookupType(const JsonValue& entry, const TypeTable<Parser>& table) {
    const JsonValue type = JsonObject(entry).required("type");
    const std::string name = type.string();
    const auto it = table.find(name);
    if (it != table.end()) return it->second;
    std::vector<std::string> names;
    std::string list;
    for (const auto& e : table) {
        names.push_back(e.first);
        list += (list.empty() ? "\"" : ", \"") + e.first + "\"";
    }
    type.fail("unknown value \"" + excerpt(name) + "\"" + didYouMean(name, names) + "; allowed: " + list);
}

// A section's Params: its value in the file, or an empty object when the file has none.
template <typename Parse>
void parseSection(Params& top, const char* key, const TypeSpec& spec, Parse parse) {
    const std::optional<JsonValue> v = top.value(key);
    Params section(v ? *v : JsonValue::emptyObject(std::string("/") + key, top.self().file()), {&spec});
    parse(section);
    section.finish();
}

template <typename Parser, typename Apply>
void parseList(Params& top, const char* key, const TypeTable<Parser>& table, Apply apply) {
    const std::optional<JsonValue> list = top.value(key);
    if (!list) return;
    for (size_t i = 0; i < list->size(); ++i) {
        const JsonValue item = list->at(i);
        const TypeEntry<Parser>& entry = lookupType(item, table);
        Params params(item, {&kTypeKeySpec, entry.spec});
        apply(entry, params);
        params.finish();
    }
}

}  // namespace

LoadedScene loadSceneFromText(const std::string& text, const std::string& file, const std::string& baseDir,
                              const std::vector<std::string>& overrides) {
    JsonDocument document(text, file);
    for (const std::string& o : overrides) document.applyOverride(o);

    LoadedScene out;
    out.file = file;
    Params top(document.root(), {&kSceneSpec});
    top.integer("version");  // 1, the only version; the table's range says so
    parseSection(top, "film", kFilmSpec, [&](Params& p) { parseFilm(p, out.film); });
    parseSection(top, "camera", kCameraSpec, [&](Params& p) { parseCamera(p, out.camera); });
    parseSection(top, "render", kRenderSpec, [&](Params& p) { parseRender(p, out.render); });
    const std::string stem = std::filesystem::path(file).stem().string();
    parseSection(top, "output", kOutputSpec, [&](Params& p) { parseOutput(p, out.output, stem.empty() ? "penumbra" : stem); });

    SceneBuilder builder(out.scene, out.render, std::filesystem::path(baseDir));
    if (const auto materials = top.value("materials")) {
        JsonObject table(*materials);
        for (const std::string& name : materials->keys()) {
            const JsonValue item = table.required(name);
            const TypeEntry<MaterialParser>& entry = lookupType(item, materialTypes());
            Params params(item, {&kTypeKeySpec, entry.spec});
            std::unique_ptr<Material> material = entry.parse(params);
            if (std::unique_ptr<BumpMap> bump = parseBump(params)) material->setBump(std::move(bump));
            builder.addMaterial(name, std::move(material));
            params.finish();
        }
    }
    parseList(top, "lights", lightTypes(), [&](const auto& entry, Params& p) { entry.parse(p, builder); });
    parseList(top, "objects", objectTypes(), [&](const auto& entry, Params& p) { entry.parse(p, builder); });
    top.finish();
    return out;
}

LoadedScene loadScene(const std::string& path, const std::vector<std::string>& overrides) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneError(path, "cannot open the scene file");
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    return loadSceneFromText(buffer.str(), path, dir.empty() ? "." : dir.string(), overrides);
}

}  // namespace penumbra
