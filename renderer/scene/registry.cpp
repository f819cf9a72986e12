#include "scene/registry.h"

#include "materials/matte.h"

namespace penumbra {

const std::map<std::string, MaterialParser>& materialParsers() {
    static const std::map<std::string, MaterialParser> table = {
        {"glass", parseGlassMaterial},
        {"matte", parseMatteMaterial},
        {"mirror", parseMirrorMaterial},
        {"plastic", parsePlasticMaterial},
        {"whitted", parseWhittedMaterial},
    };
    return table;
}

const std::map<std::string, LightParser>& lightParsers() {
    static const std::map<std::string, LightParser> table = {
        {"point", parsePointLight},
        {"quad", parseQuadLight},
    };
    return table;
}

const std::map<std::string, ObjectParser>& objectParsers() {
    static const std::map<std::string, ObjectParser> table = {
        {"cone", parseConeObject},
        {"cylinder", parseCylinderObject},
        {"disk", parseDiskObject},
        {"mesh", parseMeshObject},
        {"quad", parseQuadObject},
        {"sphere", parseSphereObject},
    };
    return table;
}

void checkShape(JsonObject& object, const std::string& problem) {
    if (!problem.empty()) object.value().fail(problem);
}

Axis parseAxis(JsonObject& object) {
    const Vec3 base = object.required("base").vec3();
    const JsonValue topKey = object.required("top");
    const Vec3 top = topKey.vec3();
    if (base == top) topKey.fail("top must differ from base (the axis would have no direction)");
    return {base, top};
}

std::filesystem::path SceneBuilder::resolve(const std::string& path) const {
    const std::filesystem::path p(path);
    return p.is_absolute() ? p : baseDir_ / p;
}

void SceneBuilder::addMaterial(const std::string& name, std::unique_ptr<Material> material) {
    scene_.materials.push_back(std::move(material));
    scene_.materialNames.push_back(name);
}

uint32_t SceneBuilder::material(JsonObject& object) {
    const std::optional<JsonValue> key = object.optional("material");
    if (!key) {
        if (defaultMaterial_ < 0) {
            // pbrt's and Mitsuba's default surface: a 50% grey diffuse reflector.
            defaultMaterial_ = int(scene_.materials.size());
            addMaterial("(default)", std::make_unique<MatteMaterial>(TexturedColor(Color(0.5f))));
        }
        return uint32_t(defaultMaterial_);
    }
    const std::string name = key->string();
    for (size_t i = 0; i < scene_.materialNames.size(); ++i)
        if (scene_.materialNames[i] == name) return uint32_t(i);
    std::string known;
    for (const std::string& n : scene_.materialNames)
        if (n != "(default)") known += (known.empty() ? "\"" : ", \"") + n + "\"";
    key->fail("unknown material \"" + name + "\"; defined in \"materials\": " + (known.empty() ? "none" : known));
}

}  // namespace penumbra
