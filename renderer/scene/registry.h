// The tables that map a scene file's "type" strings to their parsers: adding an object,
// light or material type is one line in registry.cpp plus a parse_<type>.cpp file.
// Each parser reads its own keys from the JsonObject (the loader calls finish() after it).
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "geometry/analytic_shapes.h"
#include "geometry/parallelogram.h"
#include "scene/json_reader.h"
#include "scene/render_scene.h"
#include "textures/bump.h"
#include "textures/texture.h"

namespace penumbra {

// What parsers may touch while the scene is built.
class SceneBuilder {
  public:
    SceneBuilder(RenderScene& scene, const RenderSettings& settings, std::filesystem::path baseDir)
        : scene_(scene), settings_(settings), baseDir_(std::move(baseDir)) {}

    RenderScene& scene() { return scene_; }
    // The "render" section, parsed before any light or object.
    const RenderSettings& settings() const { return settings_; }
    // Resolves a relative path against the scene file's folder.
    std::filesystem::path resolve(const std::string& path) const;
    // The optional "material" key: a name from "materials", or the default grey matte.
    uint32_t material(JsonObject& object);
    void addMaterial(const std::string& name, std::unique_ptr<Material> material);

    // A geometry set of its own (a mesh), registered in the order parsers add them.
    void addGeometry(std::unique_ptr<Geometry> geometry) { scene_.geometries.push_back(std::move(geometry)); }
    // The scene's one set named `key` (e.g. every cone), made from `args` on first use.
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
    int defaultMaterial_ = -1;
    std::map<std::string, Geometry*> sharedGeometries_;
};

using MaterialParser = std::unique_ptr<Material> (*)(JsonObject& object);
using LightParser = void (*)(JsonObject& object, SceneBuilder& builder);
using ObjectParser = void (*)(JsonObject& object, SceneBuilder& builder);

const std::map<std::string, MaterialParser>& materialParsers();
const std::map<std::string, LightParser>& lightParsers();
const std::map<std::string, ObjectParser>& objectParsers();

// Parsers, one file each.
std::unique_ptr<Material> parseMatteMaterial(JsonObject& object);
std::unique_ptr<Material> parsePlasticMaterial(JsonObject& object);
std::unique_ptr<Material> parseMirrorMaterial(JsonObject& object);
std::unique_ptr<Material> parseGlassMaterial(JsonObject& object);
std::unique_ptr<Material> parseWhittedMaterial(JsonObject& object);
void parseQuadLight(JsonObject& object, SceneBuilder& builder);
void parsePointLight(JsonObject& object, SceneBuilder& builder);
void parseQuadObject(JsonObject& object, SceneBuilder& builder);
void parseMeshObject(JsonObject& object, SceneBuilder& builder);
void parseCylinderObject(JsonObject& object, SceneBuilder& builder);
void parseConeObject(JsonObject& object, SceneBuilder& builder);
void parseSphereObject(JsonObject& object, SceneBuilder& builder);
void parseDiskObject(JsonObject& object, SceneBuilder& builder);

// A colour parameter that may be a constant (number or [r,g,b], channels in [0, maxValue]) or a
// procedural texture object {"texture": type, ...} (scene/parse_texture.cpp); `fallback` when
// the key is absent.
TexturedColor parseTexturedColor(JsonObject& object, const std::string& key, const Color& fallback, float maxValue);
// A scalar parameter, constant or textured ({"texture": ..., "values": [...]}), within [lo, hi].
TexturedScalar parseTexturedScalar(JsonObject& object, const std::string& key, float fallback, double lo, double hi);
// The optional "bump" key every material accepts: {"texture": type, "amount": a, ...}.
std::unique_ptr<BumpMap> parseBump(JsonObject& material);
// Placement shared by meshes and textures: {"scale", "rotate", "translate"} (scene/parse_transform.cpp).
Transform parseTransform(const JsonValue& value);

// Shared by the analytic-shape parsers: fails at the object's path with the shape's own
// validation message (geometry/<shape>.h) when it is not empty.
void checkShape(JsonObject& object, const std::string& problem);
// "base" and "top" of an axial shape (cylinder, cone), which must differ.
struct Axis {
    Vec3 base, top;
};
Axis parseAxis(JsonObject& object);

// Shared by parsers: a parallelogram from "corner", "edge_u", "edge_v" with positive area.
Parallelogram parseParallelogram(JsonObject& object);

}  // namespace penumbra
