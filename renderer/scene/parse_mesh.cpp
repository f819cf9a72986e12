// "mesh" object: {"file": OBJ path (relative to the scene file), "transform", "material"}.
// "transform": see scene/parse_transform.cpp.
#include "core/error.h"
#include "math/transform.h"
#include "scene/obj_loader.h"
#include "scene/registry.h"

namespace penumbra {

void parseMeshObject(JsonObject& object, SceneBuilder& builder) {
    const JsonValue fileKey = object.required("file");
    const std::optional<JsonValue> transformKey = object.optional("transform");
    const Transform worldFromObject = transformKey ? parseTransform(*transformKey) : Transform();
    const uint32_t material = builder.material(object);
    auto mesh = std::make_unique<TriangleMesh>();
    try {
        *mesh = loadObj(builder.resolve(fileKey.string()));
    } catch (const Error& e) {
        fileKey.fail(e.what());
    }
    for (Vec3& p : mesh->positions) p = worldFromObject.point(p);
    for (Vec3& n : mesh->normals) n = normalize(worldFromObject.normal(n));
    if (worldFromObject.swapsHandedness())  // keep the winding's outside outside
        for (size_t i = 0; i < mesh->indices.size(); i += 3) std::swap(mesh->indices[i + 1], mesh->indices[i + 2]);
    mesh->material = material;
    mesh->objectFromWorld = worldFromObject.inverse();
    builder.addGeometry(std::move(mesh));
}

}  // namespace penumbra
