#include "scene/loader.h"

#include <cmath>
#include <fstream>
#include <future>
#include <sstream>

#include "core/error.h"
#include "core/file.h"
#include "core/parallel.h"
#include "math/hash.h"
#include "scene/json_document.h"
#include "scene/json_node.h"
#include "scene/registry.h"
#include "scene/sections.h"

namespace penumbra {

const TypeSpec kSceneSpec{
    "section", "scene", "the top level of a scene file",
    {Param::integer("version").within(1, 1).byDefault(1).means("scene format version; only 1 exists"),
     Param::object("film", "film").defaultIs("see below").means("image size and crop"),
     Param::object("camera", "camera").defaultIs("see below").means("pinhole camera"),
     Param::object("render", "render").defaultIs("see below").means("sampling settings"),
     Param::object("output", "output").defaultIs("see below").means("files written"),
     Param::custom("materials", "object: name → material").defaultIs("`{}`").means("named materials objects refer to"),
     Param::custom("lights", "array of lights").defaultIs("`[]`").means("emitters"),
     Param::custom("prototypes", "object: name → prototype").defaultIs("`{}`").means("named groups of objects that `instance` and `instance_set` place"),
     Param::custom("objects", "array of objects").defaultIs("`[]`").means("geometry")}};

const TypeSpec kPrototypeSpec{
    "section", "prototype", "a named group of objects in an object space of its own, placed by instances",
    {Param::custom("objects", "array of objects").required().means("the prototype's geometry: any objects but instances")},
    "A prototype by itself renders nothing; each instance places a copy, and every copy shares one set of "
    "primitives and one BVH. A prototype no instance uses costs nothing."};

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

// Builds a LoadedScene from the reader's sections and objects. The sections' order is the
// format's, not the file's: render before lights (a quad light samples as render says), and
// materials and lights before any object.
class SceneLoader final : public SceneJsonHandler {
  public:
    SceneLoader(LoadedScene& out, const std::string& file, const std::string& baseDir)
        : out_(out), file_(file), builder_(out.scene, out.render, std::filesystem::path(baseDir)) {}

    void sections(const JsonValue& topValue) override {
        top_.emplace(topValue, std::initializer_list<const TypeSpec*>{&kSceneSpec});
        Params& top = *top_;
        top.integer("version");  // 1, the only version; the table's range says so
        section("film", kFilmSpec, [&](Params& p) { parseFilm(p, out_.film); });
        section("camera", kCameraSpec, [&](Params& p) { parseCamera(p, out_.camera); });
        section("render", kRenderSpec, [&](Params& p) { parseRender(p, out_.render); });
        const std::string stem = std::filesystem::path(file_).stem().string();
        section("output", kOutputSpec, [&](Params& p) { parseOutput(p, out_.output, stem.empty() ? "penumbra" : stem, out_.render); });
        if (const auto materials = top.value("materials")) {
            JsonObject table(*materials);  // must be an object
            // By index, not by name: a lookup per name made 10^5 materials take minutes.
            for (size_t i = 0; i < materials->memberCount(); ++i) {
                const std::string name(materials->keyAt(i));
                const JsonValue item = materials->memberAt(i);
                const TypeEntry<MaterialParser>& entry = lookupType(item, materialTypes());
                Params params(item, {&kTypeKeySpec, entry.spec});
                std::unique_ptr<Material> material = entry.parse(params);
                if (std::unique_ptr<BumpMap> bump = parseBump(params)) material->setBump(std::move(bump));
                builder_.addMaterial(name, std::move(material));
                params.finish();
            }
        }
        if (const auto lights = top.value("lights"))
            for (size_t i = 0; i < lights->size(); ++i) entry(lights->at(i), lightTypes(), builder_);
        if (const auto prototypes = top.value("prototypes")) {
            JsonObject table(*prototypes);  // must be an object
            for (size_t i = 0; i < prototypes->memberCount(); ++i)
                prototype(std::string(prototypes->keyAt(i)), prototypes->memberAt(i));
        }
        if (const auto objects = top.value("objects")) objects->size();  // must be an array; its elements come one by one
        top.finish();
    }

    void object(const JsonValue& element) override { entry(element, objectTypes(), builder_); }

  private:
    // A section's Params: its value in the file, or an empty object when the file has none.
    template <typename Parse>
    void section(const char* key, const TypeSpec& spec, Parse parse) {
        std::optional<JsonValue> v = top_->value(key);
        if (!v) {  // an empty object, which names itself as "its defaults" in messages
            defaults_.push_back(std::make_unique<JsonTree>());
            JsonTree& tree = *defaults_.back();
            tree.nodes.emplace_back().kind = JsonNode::Kind::Object;
            tree.rootPath = std::string("/") + key;
            tree.file = &file_;
            v = JsonValue(tree, 0);
        }
        Params params(*v, {&spec});
        parse(params);
        params.finish();
    }
    template <typename Parser>
    void entry(const JsonValue& item, const TypeTable<Parser>& table, SceneBuilder& builder) {
        const TypeEntry<Parser>& e = lookupType(item, table);
        Params params(item, {&kTypeKeySpec, e.spec});
        e.parse(params, builder);
        params.finish();
    }
    // One entry of "prototypes", complete (prepared, bounded) before any object can place it.
    void prototype(const std::string& name, const JsonValue& value) {
        Params params(value, {&kPrototypeSpec});
        auto made = std::make_unique<Prototype>();
        made->name = name;
        SceneBuilder inside(builder_, *made);
        const JsonValue objects = *params.value("objects");
        for (size_t i = 0; i < objects.size(); ++i) entry(objects.at(i), objectTypes(), inside);
        params.finish();
        for (const std::unique_ptr<Geometry>& g : made->geometries) {
            g->prepare(out_.render.shapeStorage);
            made->bounds = unite(made->bounds, g->bounds());
        }
        out_.scene.prototypes.push_back(std::move(made));
    }

  public:
    const std::vector<std::filesystem::path>& inputs() const { return builder_.inputs(); }

  private:
    LoadedScene& out_;
    const std::string& file_;
    SceneBuilder builder_;
    std::optional<Params> top_;
    std::vector<std::unique_ptr<JsonTree>> defaults_;
};

// Whether an override only picks which part of the image a render makes, or where it goes:
// those stay out of the scene hash, so the tiles and sample parts of one image share it.
bool picksPartOrOutput(std::string_view assignment) {
    const std::string_view key = assignment.substr(0, assignment.find('='));
    for (std::string_view part : {"film.tile", "film.pixel_bounds", "film.crop_window", "render.spp_split", "output"})
        if (key == part || (key.size() > part.size() && key.substr(0, part.size()) == part && key[part.size()] == '.'))
            return true;
    return false;
}

uint64_t sceneHashOf(std::string_view text, const std::vector<std::string>& overrides) {
    uint64_t h = hashBytes(text);
    for (const std::string& o : overrides)
        if (!picksPartOrOutput(o)) h = hashBytes(o, h);
    return h;
}

}  // namespace

LoadedScene loadSceneFromText(std::string_view text, const std::string& file, const std::string& baseDir,
                              const std::vector<std::string>& overrides) {
    auto read = [&](bool buffered) {
        LoadedScene out;
        out.file = file;
        SceneLoader loader(out, file, baseDir);
        readSceneJson(text, file, overrides, buffered, loader);
        for (const std::filesystem::path& p : loader.inputs()) out.inputFiles.push_back(p.string());
        return out;
    };
    LoadedScene scene;
    try {
        scene = read(false);
    } catch (const ReadBuffered&) {
        scene = read(true);  // a key follows "objects": read again, building the elements after the file
    }
    // The hash reads the whole text once more (0.75 instructions a byte, callgrind): on a
    // thread of its own while the geometries prepare, which run on this one.
    std::future<uint64_t> hash = std::async(activeThreadLimit() >= 2 ? std::launch::async : std::launch::deferred,
                                            [&] { return sceneHashOf(text, overrides); });
    for (const std::unique_ptr<Geometry>& g : scene.scene.geometries) g->prepare(scene.render.shapeStorage);
    scene.sceneHash = hash.get();
    return scene;
}

LoadedScene loadScene(const std::string& path, const std::vector<std::string>& overrides) {
    // Mapped, not read: the text is parsed where the page cache has it, with no copy.
    const std::string where = excerpt(path, 100);
    std::optional<MappedFile> mapped;
    std::string piped;  // "-": standard input
    try {
        if (path == "-")
            piped = readInputFile(path, "scene file");
        else
            mapped.emplace(path, "scene file");
    } catch (const Error& e) {
        throw SceneError(where, std::string(e.what()).substr(where.size() + 2));
    }
    const std::string_view text =
        mapped ? std::string_view(reinterpret_cast<const char*>(mapped->data()), mapped->size()) : std::string_view(piped);
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    return loadSceneFromText(text, path, dir.empty() ? "." : dir.string(), overrides);
}

}  // namespace penumbra
