#include "scene/loader.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "scene/json_reader.h"
#include "scene/registry.h"

namespace penumbra {

namespace {

using nlohmann::json;

// "file:line:column: message" for a JSON syntax error at byte offset `byte` (1-based, as
// nlohmann reports the position after the offending character).
[[noreturn]] void throwSyntaxError(const std::string& text, const std::string& file, size_t byte, const std::string& what) {
    size_t line = 1, column = 1;
    for (size_t i = 0; i + 1 < byte && i < text.size(); ++i) {  // byte 0: unknown, report 1:1
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    // nlohmann's message reads "[json.exception.parse_error.101] parse error at line L, column C: detail".
    std::string detail = what;
    const size_t colon = detail.find(": ");
    if (colon != std::string::npos) detail = detail.substr(colon + 2);
    throw SceneError(file + ":" + std::to_string(line) + ":" + std::to_string(column), detail);
}

void applyOverride(json& root, const std::string& file, const std::string& assignment) {
    const size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
        throw SceneError(file, "--set \"" + assignment + "\": expected key.path=value");
    const std::string keyPath = assignment.substr(0, eq), text = assignment.substr(eq + 1);
    json value = json::parse(text, nullptr, false);
    if (value.is_discarded()) value = text;  // not JSON: a plain string such as a file name
    json* node = &root;
    std::stringstream keys(keyPath);
    std::string key;
    while (std::getline(keys, key, '.')) {
        if (key.empty()) throw SceneError(file, "--set \"" + assignment + "\": empty key in the path");
        if (node->is_array()) {
            const bool isIndex = key.find_first_not_of("0123456789") == std::string::npos;
            if (!isIndex || std::stoull(key) >= node->size())
                throw SceneError(file, "--set \"" + assignment + "\": \"" + key + "\" is not an index of that array (size " +
                                           std::to_string(node->size()) + ")");
            node = &(*node)[std::stoull(key)];
        } else {
            if (!node->is_object()) *node = json::object();
            node = &(*node)[key];
        }
    }
    *node = std::move(value);
}

template <typename Parser>
Parser lookupType(JsonObject& object, const std::map<std::string, Parser>& table) {
    const JsonValue type = object.required("type");
    std::vector<std::string> names;
    for (const auto& entry : table) names.push_back(entry.first);
    return table.at(type.choice(names));
}

void parseFilm(JsonObject film, LoadedScene& out) {
    if (auto v = film.optional("width")) out.film.width = int(v->integer(1, 1 << 16));
    if (auto v = film.optional("height")) out.film.height = int(v->integer(1, 1 << 16));
    const int w = out.film.width, h = out.film.height;
    out.film.window = {0, w, 0, h};
    // null means "not given", so the command line can clear a window the file sets.
    auto present = [](std::optional<JsonValue> v) { return v && !v->isNull() ? v : std::nullopt; };
    const auto crop = present(film.optional("crop_window"));
    const auto bounds = present(film.optional("pixel_bounds"));
    if (crop && bounds) bounds->fail("give either crop_window or pixel_bounds, not both");
    if (crop) {
        const std::vector<double> c = crop->numbers(4);
        if (!(0 <= c[0] && c[0] < c[1] && c[1] <= 1 && 0 <= c[2] && c[2] < c[3] && c[3] <= 1))
            crop->fail("expected [x0, x1, y0, y1] with 0 <= x0 < x1 <= 1 and 0 <= y0 < y1 <= 1");
        // pbrt's rule: the pixels whose centres the crop window covers.
        out.film.window = {int(std::ceil(w * c[0])), int(std::ceil(w * c[1])), int(std::ceil(h * c[2])),
                           int(std::ceil(h * c[3]))};
        if (out.film.window.width() <= 0 || out.film.window.height() <= 0)
            crop->fail("the crop window covers no pixel centre at this resolution");
    }
    if (bounds) {
        const std::vector<double> b = bounds->numbers(4);
        for (double x : b)
            if (x != std::floor(x)) bounds->fail("pixel bounds must be whole numbers");
        if (!(0 <= b[0] && b[0] < b[1] && b[1] <= w && 0 <= b[2] && b[2] < b[3] && b[3] <= h))
            bounds->fail("expected [x0, x1, y0, y1] with 0 <= x0 < x1 <= " + std::to_string(w) +
                         " and 0 <= y0 < y1 <= " + std::to_string(h));
        out.film.window = {int(b[0]), int(b[1]), int(b[2]), int(b[3])};
    }
    film.finish();
}

void parseCamera(JsonObject camera, LoadedScene& out) {
    CameraDesc& c = out.camera;
    if (auto v = camera.optional("position")) c.position = v->vec3();
    if (auto v = camera.optional("look_at")) c.lookAt = v->vec3();
    std::optional<JsonValue> up = camera.optional("up");
    if (up) c.up = up->vec3();
    if (auto v = camera.optional("vfov")) {
        c.vfovDegrees = float(v->number());
        if (!(c.vfovDegrees > 0 && c.vfovDegrees < 180)) v->fail("vfov must be in (0, 180) degrees");
    }
    const Vec3 forward = c.lookAt - c.position;
    if (!(length(forward) > 0)) camera.value().fail("look_at must differ from position");
    if (!(length(cross(normalize(forward), c.up)) > 1e-6f))
        (up ? *up : camera.value()).fail("up must not be zero or parallel to the viewing direction");
    camera.finish();
}

void parseRender(JsonObject render, LoadedScene& out) {
    RenderSettings& r = out.render;
    if (auto v = render.optional("spp")) r.spp = int(v->integer(1, 1 << 20));
    if (auto v = render.optional("max_depth")) r.maxDepth = int(v->integer(0, 1000));
    if (auto v = render.optional("seed")) r.seed = v->unsignedInteger();
    if (auto v = render.optional("tile_size")) r.tileSize = int(v->integer(1, 1024));
    if (auto v = render.optional("throughput_cutoff")) r.throughputCutoff = float(v->nonNegativeNumber());
    if (auto v = render.optional("light_sampling"))
        r.lightSampling = v->choice({"area", "solid_angle"}) == "area" ? LightSampling::Area : LightSampling::SolidAngle;
    if (auto v = render.optional("estimator")) r.shadow.ratioEstimator = v->choice({"monte_carlo", "ratio"}) == "ratio";
    if (auto v = render.optional("camera_sampling"))
        r.cameraSampling = v->choice({"stratified", "sobol"}) == "sobol" ? CameraSampling::Sobol : CameraSampling::Stratified;
    if (auto v = render.optional("adaptive")) {
        // More camera samples where a pixel's own samples disagree: rounds of spp samples until
        // the relative standard error is at most target_error, or max_spp.
        JsonObject a(*v);
        r.adaptive.enabled = true;
        if (auto m = a.optional("max_spp")) r.adaptive.maxSpp = int(m->integer(1, 1 << 20));
        if (auto t = a.optional("target_error")) r.adaptive.targetError = float(t->positiveNumber());
        a.finish();
    }
    if (auto v = render.optional("shadow_samples")) {
        JsonObject s(*v);
        // Rounded up to even: the estimator splits samples into two equal streams.
        auto even = [](long long n) { return int(n + (n & 1)); };
        if (auto m = s.optional("min")) r.shadow.minSamples = even(m->integer(1, 1 << 16));
        if (auto m = s.optional("max")) r.shadow.maxSamples = even(m->integer(1, 1 << 16));
        if (auto t = s.optional("tolerance")) r.shadow.tolerance = float(t->nonNegativeNumber());
        if (r.shadow.maxSamples < r.shadow.minSamples) {
            auto m = s.optional("max");
            (m ? *m : s.value()).fail("max (" + std::to_string(r.shadow.maxSamples) + ") must be >= min (" +
                                     std::to_string(r.shadow.minSamples) + ")");
        }
        s.finish();
    }
    render.finish();
}

void parseOutput(JsonObject output, LoadedScene& out, const std::string& sceneStem) {
    OutputSettings& o = out.output;
    o.path = sceneStem + ".exr";
    if (auto v = output.optional("path")) o.path = v->string();
    if (o.path.empty()) output.value().fail("path must not be empty");
    if (auto v = output.optional("preview")) o.preview = v->isNull() ? std::string() : v->string();
    if (auto v = output.optional("aovs")) {
        static const std::vector<std::pair<std::string, Aov>> names = {
            {"depth", Aov::Depth},     {"normal", Aov::Normal}, {"albedo", Aov::Albedo},
            {"samples", Aov::Samples}, {"spp", Aov::Spp},       {"error", Aov::Error}};
        std::vector<std::string> allowed;
        for (const auto& n : names) allowed.push_back(n.first);
        for (size_t i = 0; i < v->size(); ++i) {
            const std::string name = v->at(i).choice(allowed);
            for (const auto& n : names)
                if (n.first == name) o.aovs |= uint32_t(n.second);
        }
    }
    if (auto v = output.optional("format"))
        o.exr.beautyFormat = v->choice({"half", "float"}) == "float" ? PixelFormat::Float : PixelFormat::Half;
    if (auto v = output.optional("compression"))
        o.exr.compression = v->choice({"none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab"});
    if (auto v = output.optional("display")) o.display = v->string();
    if (auto v = output.optional("view")) o.view = v->string();
    output.finish();
}

template <typename Parser, typename Apply>
void parseList(JsonObject& root, const char* key, const std::map<std::string, Parser>& table, Apply apply) {
    const std::optional<JsonValue> list = root.optional(key);
    if (!list) return;
    for (size_t i = 0; i < list->size(); ++i) {
        JsonObject entry(list->at(i));
        const Parser parser = lookupType(entry, table);
        apply(parser, entry);
        entry.finish();
    }
}

}  // namespace

LoadedScene loadSceneFromText(const std::string& text, const std::string& file, const std::string& baseDir,
                              const std::vector<std::string>& overrides) {
    json root;
    try {
        root = json::parse(text, nullptr, true, /*ignore_comments=*/true);
    } catch (const json::parse_error& e) {
        throwSyntaxError(text, file, e.byte, e.what());
    } catch (const json::out_of_range& e) {
        // A number literal too large for a double ("1e999"); nlohmann names the literal but
        // not where it is, so locate its first occurrence.
        const std::string what = e.what();
        const size_t open = what.find('\''), close = what.rfind('\'');
        const std::string literal = open < close ? what.substr(open + 1, close - open - 1) : "";
        const size_t at = literal.empty() ? std::string::npos : text.find(literal);
        throwSyntaxError(text, file, at == std::string::npos ? 0 : at + 1,
                         ": number out of range (not a finite double): " + literal);
    }
    for (const std::string& o : overrides) applyOverride(root, file, o);

    LoadedScene out;
    out.file = file;
    const JsonValue rootValue(root, "", file);
    JsonObject top(rootValue);
    if (auto v = top.optional("version"))
        if (v->integer(1, 1000) != 1) v->fail("this Penumbra reads scene format version 1");

    // Empty sections come from a static object so the JsonValue's reference stays valid.
    static const json kEmpty = json::object();
    auto sectionOrEmpty = [&](const char* key) {
        const std::optional<JsonValue> v = top.optional(key);
        return JsonObject(v ? *v : JsonValue(kEmpty, std::string("/") + key, file));
    };
    parseFilm(sectionOrEmpty("film"), out);
    parseCamera(sectionOrEmpty("camera"), out);
    parseRender(sectionOrEmpty("render"), out);
    const std::string stem = std::filesystem::path(file).stem().string();
    parseOutput(sectionOrEmpty("output"), out, stem.empty() ? "penumbra" : stem);

    SceneBuilder builder(out.scene, out.render, std::filesystem::path(baseDir));
    if (const auto materials = top.optional("materials")) {
        JsonObject table(*materials);
        for (auto it = materials->raw().begin(); it != materials->raw().end(); ++it) {
            JsonObject entry(table.required(it.key()));
            const MaterialParser parser = lookupType(entry, materialParsers());
            std::unique_ptr<Material> material = parser(entry);
            if (std::unique_ptr<BumpMap> bump = parseBump(entry)) material->setBump(std::move(bump));
            builder.addMaterial(it.key(), std::move(material));
            entry.finish();
        }
    }
    parseList(top, "lights", lightParsers(), [&](LightParser parser, JsonObject& entry) { parser(entry, builder); });
    parseList(top, "objects", objectParsers(), [&](ObjectParser parser, JsonObject& entry) { parser(entry, builder); });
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
