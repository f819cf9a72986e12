#include "core/error.h"
#include "scene/registry.h"

#include <algorithm>
#include <charconv>

#include "materials/matte.h"

namespace penumbra {

TypeTable<MaterialParser>& materialTypes() {
    static TypeTable<MaterialParser> table = {
        {"glass", {&kGlassSpec, parseGlassMaterial}},
        {"matte", {&kMatteSpec, parseMatteMaterial}},
        {"mirror", {&kMirrorSpec, parseMirrorMaterial}},
        {"plastic", {&kPlasticSpec, parsePlasticMaterial}},
        {"whitted", {&kWhittedSpec, parseWhittedMaterial}},
    };
    return table;
}

TypeTable<LightParser>& lightTypes() {
    static TypeTable<LightParser> table = {
        {"point", {&kPointLightSpec, parsePointLight}},
        {"quad", {&kQuadLightSpec, parseQuadLight}},
    };
    return table;
}

TypeTable<ObjectParser>& objectTypes() {
    static TypeTable<ObjectParser> table = {
        {"cone", {&kConeSpec, parseConeObject}},
        {"cone_set", {&kConeSetSpec, parseConeSetObject}},
        {"cylinder", {&kCylinderSpec, parseCylinderObject}},
        {"cylinder_set", {&kCylinderSetSpec, parseCylinderSetObject}},
        {"disk", {&kDiskSpec, parseDiskObject}},
        {"disk_set", {&kDiskSetSpec, parseDiskSetObject}},
        {"instance", {&kInstanceSpec, parseInstanceObject}},
        {"instance_set", {&kInstanceSetSpec, parseInstanceSetObject}},
        {"mesh", {&kMeshSpec, parseMeshObject}},
        {"quad", {&kQuadSpec, parseQuadObject}},
        {"sphere", {&kSphereSpec, parseSphereObject}},
        {"sphere_set", {&kSphereSetSpec, parseSphereSetObject}},
    };
    return table;
}

TypeTable<PatternParser>& patternTypes() {
    static TypeTable<PatternParser> table = {
        {"checker", {&kCheckerSpec, parseCheckerPattern}},
        {"marble", {&kMarbleSpec, parseMarblePattern}},
        {"noise", {&kNoiseSpec, parseNoisePattern}},
        {"turbulence", {&kTurbulenceSpec, parseTurbulencePattern}},
        {"wood", {&kWoodSpec, parseWoodPattern}},
    };
    return table;
}

std::vector<const TypeSpec*> allTypeSpecs() {
    std::vector<const TypeSpec*> all = {&kSceneSpec,   &kFilmSpec,   &kCameraSpec,    &kRenderSpec, &kAdaptiveSpec,
                                        &kShadowSamplesSpec, &kOutputSpec, &kTransformSpec, &kRotateSpec, &kPrototypeSpec};
    auto append = [&](const auto& table) {
        for (const auto& entry : table) all.push_back(entry.second.spec);
    };
    append(materialTypes());
    append(lightTypes());
    append(objectTypes());
    all.push_back(&kTextureSpec);
    all.push_back(&kBumpSpec);
    append(patternTypes());
    return all;
}

const TypeSpec kTypeKeySpec{"section", "(typed entry)", "the key that names an entry's type",
                            {Param::string("type").required().means("the entry's type")}};

Param lightGroupParam() {
    return Param::string("group").defaultIs("`\"<type>_<index>\"` (e.g. `quad_0`)").means(
        "light group for the `light_groups` and `shadow` AOVs: letters, digits and `_`; lights sharing it are one group");
}

Param objectNameParam() {
    return Param::string("name").defaultIs("`\"<type>_<index>\"` (e.g. `cone_2`: its place in `objects`)").means(
        "object name for `crypto_object`: no `/`, `[` or `]`, unique among the list's objects");
}

Param rowsNameParam() {
    return Param::string("name").defaultIs("`\"<type>_<index>\"` (its place in `objects`)").means(
        "the set's name for `crypto_object`: row r is the object `<name>[r]`; no `/`, `[` or `]`, unique among the "
        "list's objects");
}

namespace {

// A name of the shape of a default one, "<base>_<k>" (k as std::to_string writes it: no leading
// zero, at most 64 bits): its base and k.
bool splitDefaultShape(const std::string& name, std::string& base, uint64_t& k) {
    const size_t underscore = name.rfind('_');
    if (underscore == std::string::npos || underscore == 0 || underscore + 1 == name.size()) return false;
    const char* const digits = name.data() + underscore + 1;
    const char* const end = name.data() + name.size();
    if (digits[0] == '0' && end - digits > 1) return false;
    const auto [stop, problem] = std::from_chars(digits, end, k);
    if (problem != std::errc() || stop != end) return false;
    base = name.substr(0, underscore);
    return true;
}

std::string defaultName(const std::string& base, uint64_t k) { return base + "_" + std::to_string(k); }

}  // namespace

std::optional<uint32_t> SceneBuilder::defaultHolder(const NameBase& base, uint64_t k) {
    const std::vector<DefaultRun>& runs = base.runs;
    const auto after = std::upper_bound(runs.begin(), runs.end(), k, [](uint64_t x, const DefaultRun& r) { return x < r.firstK; });
    if (after == runs.begin() || k - (after - 1)->firstK >= (after - 1)->count) return std::nullopt;
    return (after - 1)->firstEntry + uint32_t(k - (after - 1)->firstK);
}

uint32_t SceneBuilder::nameBase(const std::string& base, Numbering numbering) {
    const auto [it, added] = nameBaseIndex_.try_emplace({base, numbering}, uint32_t(nameBases_.size()));
    if (added) {
        nameBases_.push_back({base, numbering, kNoBase, {}});
        const Numbering other = numbering == Numbering::Entry ? Numbering::Instance : Numbering::Entry;
        if (const auto twin = nameBaseIndex_.find({base, other}); twin != nameBaseIndex_.end()) {
            nameBases_.back().twin = twin->second;
            nameBases_[twin->second].twin = it->second;
        }
    }
    return it->second;
}

std::optional<std::string> SceneBuilder::objectName(Params& object, const std::string& base, uint64_t k, Numbering numbering) {
    const uint32_t entry = uint32_t(objectEntries_++);
    const std::optional<JsonValue> key = object.value("name");
    const JsonValue& at = key ? *key : object.self();
    // The holder is named by its key path, not its line (finding a line scans the file from its
    // start), and that path is made only for the message: its list's path, the entry's index.
    auto taken = [&](const std::string& name, uint32_t holder) {
        const std::string path = object.self().path();
        at.fail(std::string(key ? "" : "the default ") + "object name \"" + excerpt(name) + "\" is taken: " +
                path.substr(0, path.rfind('/') + 1) + std::to_string(holder) + " has it (give one of them another \"name\")");
    };
    if (key) {
        std::string name = key->string();
        // The separators of the names made from it (rows, instances: object_names.h).
        if (name.empty() || name.find_first_of("/[]") != std::string::npos)
            key->fail("object name \"" + excerpt(name) +
                      "\" must be non-empty, without '/', '[' or ']' (they join the names of set rows and instanced objects)");
        const auto [it, added] = givenNames_.emplace(name, entry);
        if (!added) taken(name, it->second);
        std::string defaultBase;
        uint64_t defaultK;
        if (splitDefaultShape(name, defaultBase, defaultK)) {
            givenDefaultShaped_ = true;
            for (const Numbering n : {Numbering::Entry, Numbering::Instance})
                if (const auto b = nameBaseIndex_.find({defaultBase, n}); b != nameBaseIndex_.end())
                    if (const std::optional<uint32_t> holder = defaultHolder(nameBases_[b->second], defaultK)) taken(name, *holder);
        }
        return name;
    }
    if (givenDefaultShaped_)
        if (const auto it = givenNames_.find(defaultName(base, k)); it != givenNames_.end()) taken(it->first, it->second);
    if (lastBase_ == kNoBase || nameBases_[lastBase_].numbering != numbering || nameBases_[lastBase_].name != base)
        lastBase_ = nameBase(base, numbering);
    NameBase& b = nameBases_[lastBase_];
    if (b.twin != kNoBase)
        if (const std::optional<uint32_t> holder = defaultHolder(nameBases_[b.twin], k)) taken(defaultName(base, k), *holder);
    DefaultRun* last = b.runs.empty() ? nullptr : &b.runs.back();
    if (last && last->firstK + last->count == k && last->firstEntry + last->count == entry)
        ++last->count;
    else
        b.runs.push_back({k, entry, 1});
    return std::nullopt;
}

uint32_t SceneBuilder::object(Params& object) {
    const std::string type = object.string("type");
    const uint64_t k = objectEntries_;
    if (std::optional<std::string> name = objectName(object, type, k, Numbering::Entry)) return objects_.addObject(std::move(*name));
    return objects_.addNumbered(type, k);
}

uint32_t SceneBuilder::objectRows(Params& object, size_t rows) {
    const std::string type = object.string("type");
    const uint64_t k = objectEntries_;
    std::optional<std::string> name = objectName(object, type, k, Numbering::Entry);
    return objects_.addRows(name ? std::move(*name) : defaultName(type, k), rows);
}

uint32_t SceneBuilder::instanceObjects(Params& object, const InstanceSet& set) {
    const Prototype& prototype = set.prototype();
    const uint64_t n = set.primitiveCount();
    if (std::optional<std::string> name = objectName(object, prototype.name, n, Numbering::Instance))
        return objects_.addInstances(std::move(*name), 1, false, prototype.objects);
    return objects_.addNumbered(prototype.name, n, &prototype.objects);
}

uint32_t SceneBuilder::instanceRowsObjects(Params& object, const InstanceSet& set, size_t rows) {
    const std::string type = object.string("type");
    const uint64_t k = objectEntries_;
    std::optional<std::string> name = objectName(object, type, k, Numbering::Entry);
    return objects_.addInstances(name ? std::move(*name) : defaultName(type, k), rows, true, set.prototype().objects);
}

Param materialParam() {
    return Param::string("material").defaultIs("grey matte").means("material name, from `materials`");
}

std::vector<Param> axisParams() {
    return {Param::vector("base").required().means("one end of the axis; any orientation"),
            Param::vector("top").required().means("the other end; must differ from `base`")};
}

void checkShape(Params& object, const std::string& problem) {
    if (!problem.empty()) object.fail(problem);
}

Axis parseAxis(Params& object) {
    const Vec3 base = object.vector("base");
    const Vec3 top = object.vector("top");
    if (base == top) object.value("top")->fail("top must differ from base (the axis would have no direction)");
    return {base, top};
}

std::filesystem::path SceneBuilder::resolve(const std::string& path) const {
    const std::filesystem::path p(path);
    root_.inputs_.push_back(p.is_absolute() ? p : baseDir_ / p);
    return root_.inputs_.back();
}

void SceneBuilder::addMaterial(const std::string& name, std::unique_ptr<Material> material) {
    if (&root_ != this) return root_.addMaterial(name, std::move(material));
    materialIndex_.emplace(name, uint32_t(scene_.materials.size()));
    scene_.materials.push_back(std::move(material));
    scene_.materialNames.push_back(name);
}

void SceneBuilder::addLight(Params& object, const char* type, std::unique_ptr<Light> light) {
    const size_t index = scene_.lights.size();
    std::string group = std::string(type) + "_" + std::to_string(index);
    if (const std::optional<JsonValue> key = object.value("group")) {
        group = key->string();
        // The name becomes part of EXR channel names (light_<group>.R): a layer name every
        // compositor reads, so nothing that separates layers or channels.
        const bool valid = !group.empty() && std::all_of(group.begin(), group.end(), [](char ch) {
            return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_';
        });
        if (!valid) key->fail("group \"" + excerpt(group) + "\" must be letters, digits and _ (it names EXR layers)");
    }
    const auto it = std::find(scene_.lightGroupNames.begin(), scene_.lightGroupNames.end(), group);
    scene_.lightGroup.push_back(uint32_t(it - scene_.lightGroupNames.begin()));
    if (it == scene_.lightGroupNames.end()) scene_.lightGroupNames.push_back(group);
    scene_.lights.push_back(std::move(light));
}

uint32_t SceneBuilder::material(Params& object) {
    if (&root_ != this) return root_.material(object);
    const std::optional<JsonValue> key = object.value("material");
    if (!key) {
        if (defaultMaterial_ < 0) {
            // pbrt's and Mitsuba's default surface: a 50% grey diffuse reflector.
            // Not in materialIndex_: no name in the file refers to it.
            defaultMaterial_ = int(scene_.materials.size());
            scene_.materials.push_back(std::make_unique<MatteMaterial>(TexturedColor(Color(0.5f))));
            scene_.materialNames.push_back("(default)");
        }
        return uint32_t(defaultMaterial_);
    }
    return materialNamed(*key);
}

uint32_t SceneBuilder::materialNamed(const JsonValue& nameValue) {
    if (&root_ != this) return root_.materialNamed(nameValue);
    const std::string name = nameValue.string();
    if (const auto it = materialIndex_.find(name); it != materialIndex_.end()) return it->second;
    std::vector<std::string> defined;
    std::string known;
    for (const std::string& n : scene_.materialNames)
        if (n != "(default)") {
            defined.push_back(n);
            if (defined.size() <= 12) known += (known.empty() ? "\"" : ", \"") + excerpt(n, 40) + "\"";
        }
    if (defined.size() > 12) known += ", … (" + std::to_string(defined.size()) + " in all)";
    nameValue.fail("unknown material \"" + excerpt(name) + "\"" + didYouMean(name, defined) + "; defined in \"materials\": " +
                   (known.empty() ? "none" : known));
}

const Prototype& SceneBuilder::prototypeNamed(const JsonValue& nameValue) {
    const std::string name = nameValue.string();
    std::vector<std::string> defined;
    std::string known;
    for (const std::unique_ptr<Prototype>& p : scene_.prototypes) {
        if (p->name == name) return *p;
        defined.push_back(p->name);
        if (defined.size() <= 12) known += (known.empty() ? "\"" : ", \"") + excerpt(p->name, 40) + "\"";
    }
    if (defined.size() > 12) known += ", … (" + std::to_string(defined.size()) + " in all)";
    nameValue.fail("unknown prototype \"" + excerpt(name) + "\"" + didYouMean(name, defined) + "; defined in \"prototypes\": " +
                   (known.empty() ? "none" : known));
}

}  // namespace penumbra
