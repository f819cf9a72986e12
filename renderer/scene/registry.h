// The tables that map a scene file's "type" strings to their parameter tables (param_spec.h)
// and parsers. A new object, light, material or texture pattern is a parse_<type>.cpp holding
// its table and its parser, plus one line in registry.cpp; its documentation row in
// scenes/README.md is generated from the table (tools/scene_docs.py). Parsers read their keys
// through Params (params.h); the loader calls finish() after them. Types may also be
// registered at run time (tests register a shape of their own).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "geometry/analytic_shapes.h"
#include "geometry/instance_set.h"
#include "geometry/parallelogram.h"
#include "math/transform.h"
#include "scene/param_spec.h"
#include "scene/params.h"
#include "scene/render_scene.h"
#include "textures/bump.h"
#include "textures/fbm.h"
#include "textures/noise.h"
#include "textures/pattern.h"
#include "textures/texture.h"

namespace penumbra {

// What parsers may touch while the scene is built: the scene's materials and prototypes, and
// the geometry list objects go to — the scene's, or a prototype's while "prototypes" is read.
class SceneBuilder {
  public:
    SceneBuilder(RenderScene& scene, const RenderSettings& settings, std::filesystem::path baseDir)
        : scene_(scene), settings_(settings), baseDir_(std::move(baseDir)), root_(*this), geometries_(scene.geometries),
          objects_(scene.objects) {}
    // The builder of one prototype's objects: the scene's materials, the prototype's geometry.
    SceneBuilder(SceneBuilder& root, Prototype& prototype)
        : scene_(root.scene_), settings_(root.settings_), baseDir_(root.baseDir_), root_(root),
          geometries_(prototype.geometries), objects_(prototype.objects), prototype_(&prototype) {}
    SceneBuilder(const SceneBuilder&) = delete;
    SceneBuilder& operator=(const SceneBuilder&) = delete;

    RenderScene& scene() { return scene_; }
    // The "render" section, parsed before any light or object.
    const RenderSettings& settings() const { return settings_; }
    // Resolves a relative path against the scene file's folder, and records it as a file the
    // scene reads (meshes, .npy sets: inputs() — no output may overwrite one).
    std::filesystem::path resolve(const std::string& path) const;
    const std::vector<std::filesystem::path>& inputs() const { return root_.inputs_; }
    // The optional "material" key (materialParam()): a name from "materials", or the default grey matte.
    uint32_t material(Params& object);
    // The scene material a name (a JSON string) refers to.
    uint32_t materialNamed(const JsonValue& name);
    void addMaterial(const std::string& name, std::unique_ptr<Material> material);
    // Adds a light of the given type with its light group: the optional "group" key
    // (lightGroupParam()), by default "<type>_<index among the scene's lights>".
    void addLight(Params& object, const char* type, std::unique_ptr<Light> light);

    // Object names (geometry/object_names.h): each parser of an object calls one of these once,
    // with the index it returns as its primitives' object. The name is the optional "name" key
    // (objectNameParam(), rowsNameParam(), …), by default "<type>_<index in its objects array>",
    // for an instance "<prototype>_<n>" (its number among the prototype's instances); a name
    // another object of the same list (the scene's, or the prototype's) already has fails.
    uint32_t object(Params& object);
    // The first of a bulk set's `rows` objects, "<name>[<row>]".
    uint32_t objectRows(Params& object, size_t rows);
    // The first object of one instance more of `set`'s prototype (its objects follow in the
    // prototype's order), or of `rows` instances named "<name>[<row>]".
    uint32_t instanceObjects(Params& object, const InstanceSet& set);
    uint32_t instanceRowsObjects(Params& object, const InstanceSet& set, size_t rows);

    // The prototype being built, or null at the top level.
    const Prototype* prototype() const { return prototype_; }
    // The scene prototype a name (a JSON string) refers to.
    const Prototype& prototypeNamed(const JsonValue& name);

    // A geometry set of its own (a mesh), registered in the order parsers add them.
    void addGeometry(std::unique_ptr<Geometry> geometry) { geometries_.push_back(std::move(geometry)); }
    // The one set named `key` (e.g. every cone) of the list being built, made from `args` on first use.
    template <typename G, typename... Args>
    G& sharedGeometry(const std::string& key, Args&&... args) {
        Geometry*& set = sharedGeometries_[key];
        if (!set) {
            auto made = std::make_unique<G>(std::forward<Args>(args)...);
            set = made.get();
            addGeometry(std::move(made));
        }
        return static_cast<G&>(*set);
    }
    // The set of every analytic shape of type Shape.
    template <typename Shape>
    AnalyticShapes<Shape>& shapes() {
        return sharedGeometry<AnalyticShapes<Shape>>(Shape::kKind);
    }

  private:
    RenderScene& scene_;
    const RenderSettings& settings_;
    std::filesystem::path baseDir_;
    std::vector<std::filesystem::path> inputs_;  // of the root builder only
    SceneBuilder& root_;  // owner of the material and prototype lookups (itself at the top level)
    // How a default name "<base>_<k>" numbers its objects: k the entry's index in the list, or
    // the instance's number among its prototype's instances.
    enum class Numbering : uint8_t { Entry, Instance };
    // Checks and records the object's name, and returns it when given ("name"); empty when the
    // object takes the default "<base>_<k>".
    std::optional<std::string> objectName(Params& object, const std::string& base, uint64_t k, Numbering numbering);

    GeometryList& geometries_;
    ObjectNames& objects_;
    size_t objectEntries_ = 0;  // objects named so far: the <index> of default names
    // Names taken in this list. Given names are few and kept in a map (name → entry). Default
    // names are many (10⁶ objects written one by one) and kept per base and numbering as runs of
    // consecutive k on consecutive entries, so a run of one type costs nothing per object. Two
    // defaults can be equal only when one base numbers both ways (a prototype named like an
    // object type), and a given name can equal one only if it has their shape "<base>_<digits>":
    // only then are the runs searched (by k, in which they are sorted).
    struct DefaultRun {
        uint64_t firstK;
        uint32_t firstEntry, count;
    };
    static constexpr uint32_t kNoBase = ~0u;
    struct NameBase {
        std::string name;
        Numbering numbering;
        uint32_t twin;  // the same name's base numbered the other way, or kNoBase
        std::vector<DefaultRun> runs;
    };
    // The entry holding the default name "<base>_<k>" of `base`'s numbering, if one does.
    static std::optional<uint32_t> defaultHolder(const NameBase& base, uint64_t k);
    // The index of (base, numbering) in nameBases_, added (and linked to its twin) on first use.
    uint32_t nameBase(const std::string& base, Numbering numbering);
    std::unordered_map<std::string, uint32_t> givenNames_;
    bool givenDefaultShaped_ = false;  // whether a given name has the shape of a default one
    std::vector<NameBase> nameBases_;
    std::map<std::pair<std::string, Numbering>, uint32_t> nameBaseIndex_;
    uint32_t lastBase_ = kNoBase;  // the base of the last default name: the next one's, usually
    Prototype* prototype_ = nullptr;
    int defaultMaterial_ = -1;
    std::unordered_map<std::string, uint32_t> materialIndex_;
    std::map<std::string, Geometry*> sharedGeometries_;
};

using MaterialParser = std::unique_ptr<Material> (*)(Params& object);
using LightParser = void (*)(Params& object, SceneBuilder& builder);
using ObjectParser = void (*)(Params& object, SceneBuilder& builder);

// A procedural pattern as a texture parser makes it: signed patterns (noise) have values in
// [-bound, bound] and are mapped to the ramp by (v + 1)/2.
struct ParsedPattern {
    std::unique_ptr<Pattern> pattern;
    bool signedValue = false;
};
using PatternParser = ParsedPattern (*)(Params& texture);

template <typename Parser>
struct TypeEntry {
    const TypeSpec* spec;
    Parser parse;
};
template <typename Parser>
using TypeTable = std::map<std::string, TypeEntry<Parser>>;

TypeTable<MaterialParser>& materialTypes();
TypeTable<LightParser>& lightTypes();
TypeTable<ObjectParser>& objectTypes();
TypeTable<PatternParser>& patternTypes();
// Every table: the sections, the shared keys and every registered type, in documentation order.
std::vector<const TypeSpec*> allTypeSpecs();

// The tables of the sections (scene/parse_sections.cpp) and of the keys several types share.
extern const TypeSpec kSceneSpec, kFilmSpec, kCameraSpec, kRenderSpec, kAdaptiveSpec, kShadowSamplesSpec, kOutputSpec;
extern const TypeSpec kTransformSpec, kRotateSpec, kTextureSpec, kBumpSpec;
// "type" of a typed entry, "material" of an object, "bump" of a material.
extern const TypeSpec kTypeKeySpec;
Param materialParam();
Param lightGroupParam();
// "name" of an object, of a bulk set (its rows are "<name>[<row>]"), of an instance and of an instance set.
Param objectNameParam();
Param rowsNameParam();
Param bumpParam();

// Parsers of the built-in types, one file each.
extern const TypeSpec kMatteSpec, kPlasticSpec, kMirrorSpec, kGlassSpec, kWhittedSpec;
std::unique_ptr<Material> parseMatteMaterial(Params& object);
std::unique_ptr<Material> parsePlasticMaterial(Params& object);
std::unique_ptr<Material> parseMirrorMaterial(Params& object);
std::unique_ptr<Material> parseGlassMaterial(Params& object);
std::unique_ptr<Material> parseWhittedMaterial(Params& object);
extern const TypeSpec kQuadLightSpec, kPointLightSpec;
void parseQuadLight(Params& object, SceneBuilder& builder);
void parsePointLight(Params& object, SceneBuilder& builder);
extern const TypeSpec kQuadSpec, kMeshSpec, kCylinderSpec, kConeSpec, kSphereSpec, kDiskSpec;
void parseQuadObject(Params& object, SceneBuilder& builder);
void parseMeshObject(Params& object, SceneBuilder& builder);
void parseCylinderObject(Params& object, SceneBuilder& builder);
void parseConeObject(Params& object, SceneBuilder& builder);
void parseSphereObject(Params& object, SceneBuilder& builder);
void parseDiskObject(Params& object, SceneBuilder& builder);
extern const TypeSpec kInstanceSpec, kInstanceSetSpec, kPrototypeSpec;
void parseInstanceObject(Params& object, SceneBuilder& builder);
void parseInstanceSetObject(Params& object, SceneBuilder& builder);
// The set of `builder`'s instances of the prototype that `object`'s "prototype" key names;
// fails inside a prototype (instances are one level deep).
InstanceSet& instancesOf(Params& object, SceneBuilder& builder);
// Adds the placement `rows` (M | t) to `set`, its objects from `firstObject` on; returns why it
// cannot (empty when added).
std::string addPlacement(InstanceSet& set, const std::array<float, 12>& rows, uint32_t firstObject);
extern const TypeSpec kConeSetSpec, kCylinderSetSpec, kSphereSetSpec, kDiskSetSpec;
void parseConeSetObject(Params& object, SceneBuilder& builder);
void parseCylinderSetObject(Params& object, SceneBuilder& builder);
void parseSphereSetObject(Params& object, SceneBuilder& builder);
void parseDiskSetObject(Params& object, SceneBuilder& builder);
extern const TypeSpec kNoiseSpec, kTurbulenceSpec, kMarbleSpec, kWoodSpec, kCheckerSpec;
ParsedPattern parseNoisePattern(Params& texture);
ParsedPattern parseTurbulencePattern(Params& texture);
ParsedPattern parseMarblePattern(Params& texture);
ParsedPattern parseWoodPattern(Params& texture);
ParsedPattern parseCheckerPattern(Params& texture);

// The keys every noise-based pattern takes (parse_noise.cpp), read into its parameter struct.
std::vector<Param> noiseBasisParams();
template <typename PatternParams>
void parseNoiseBasis(Params& texture, PatternParams& params) {
    params.seed = texture.unsignedInteger("seed");
    params.interpolation = texture.choice("interpolation") == "cosine" ? Interpolation::Cosine : Interpolation::Quintic;
    params.fbm.octaves = int(texture.integer("octaves"));
    params.fbm.persistence = texture.number("persistence");
    params.fbm.frequency = texture.number("frequency");
    params.fbm.amplitude = texture.number("amplitude");
}

// A colour parameter: a constant (number or [r, g, b] within the parameter's range) or a
// procedural texture object {"texture": pattern, ...} (scene/parse_texture.cpp).
TexturedColor parseTexturedColor(Params& object, const std::string& key);
// A scalar parameter, constant or textured ({"texture": ..., "values": [...]}), within its range.
TexturedScalar parseTexturedScalar(Params& object, const std::string& key);
// The optional "bump" key every material accepts: {"texture": pattern, "amount": a, ...}.
std::unique_ptr<BumpMap> parseBump(Params& material);
// Placement shared by meshes and textures: {"scale", "rotate", "translate"} (scene/parse_transform.cpp).
Transform parseTransform(const JsonValue& value);

// Shared by the analytic-shape parsers: fails at the object's path with the shape's own
// validation message (geometry/<shape>.h) when it is not empty.
void checkShape(Params& object, const std::string& problem);
// "base" and "top" of an axial shape (cylinder, cone), which must differ.
struct Axis {
    Vec3 base, top;
};
Axis parseAxis(Params& object);
std::vector<Param> axisParams();

// Shared by the quad object and the quad light: a parallelogram from "corner", "edge_u",
// "edge_v" with positive area.
Parallelogram parseParallelogram(Params& object);
std::vector<Param> parallelogramParams();

}  // namespace penumbra
