// "mesh" object: a triangle mesh from a Wavefront OBJ file (native Embree triangles).
#include "core/error.h"
#include "geometry/triangle_mesh.h"
#include "math/transform.h"
#include "scene/obj_loader.h"
#include "scene/registry.h"

namespace penumbra {

const TypeSpec kMeshSpec{
    "object", "mesh", "triangle mesh from a Wavefront OBJ file (native Embree triangles)",
    {Param::string("file").required().means("OBJ path, relative to the scene file's folder; polygons are "
                                           "triangulated; vertex normals, when every face has them, give smooth shading"),
     Param::object("transform", "transform").defaultIs("identity").means("placement of the mesh"), materialParam()}};

void parseMeshObject(Params& object, SceneBuilder& builder) {
    const JsonValue fileKey = *object.value("file");
    const std::optional<JsonValue> transformKey = object.value("transform");
    const Transform worldFromObject = transformKey ? parseTransform(*transformKey) : Transform();
    const uint32_t material = builder.material(object);
    auto mesh = std::make_unique<TriangleMesh>();
    const std::string file = fileKey.string();  // its own errors already name the key
    try {
        *mesh = loadObj(builder.resolve(file));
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
