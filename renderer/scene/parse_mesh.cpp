// "mesh" object: a triangle mesh from a PLY or Wavefront OBJ file (native Embree triangles).
#include <string>

#include "core/error.h"
#include "geometry/shape_validation.h"
#include "geometry/triangle_mesh.h"
#include "math/transform.h"
#include "scene/mesh_reader.h"
#include "scene/registry.h"

namespace penumbra {

const TypeSpec kMeshSpec{
    "object", "mesh", "triangle mesh from a PLY or Wavefront OBJ file (native Embree triangles)",
    {Param::string("file").required().means(
         "mesh path, relative to the scene file's folder: PLY (ASCII or binary) when the file starts with a line "
         "\"ply\", else OBJ; polygons are triangulated; vertex normals (OBJ: when every face has them) give smooth shading"),
     Param::object("transform", "transform").defaultIs("identity").means("placement of the mesh"), materialParam(),
     objectNameParam()}};

void parseMeshObject(Params& object, SceneBuilder& builder) {
    const JsonValue fileKey = *object.value("file");
    const std::optional<JsonValue> transformKey = object.value("transform");
    const Transform worldFromObject = transformKey ? parseTransform(*transformKey) : Transform();
    const uint32_t material = builder.material(object);
    auto mesh = std::make_unique<TriangleMesh>();
    const std::string file = fileKey.string();  // its own errors already name the key
    try {
        *mesh = loadMesh(builder.resolve(file).string());
    } catch (const Error& e) {
        fileKey.fail(e.what());
    }
    // The readers checked every number; the placement can still push a vertex out of the range in
    // which the renderer's products of edges stay finite (kMaxShapeMagnitude, as for shapes).
    // Without one the vertices stay as read (in the file's mapping where they lie there).
    const JsonValue& placementKey = transformKey ? *transformKey : fileKey;
    auto checkVertex = [&](size_t i, const Vec3& p) {
        if (!(isFinite(p) && maxComponent(abs(p)) <= kMaxShapeMagnitude))
            placementKey.fail(checkShapePoint(("vertex " + std::to_string(i)).c_str(), p) + (transformKey ? " after the transform" : ""));
    };
    if (transformKey) {
        std::vector<Vec3>& positions = mesh->positions.owned();
        for (size_t i = 0; i < positions.size(); ++i) {
            positions[i] = worldFromObject.point(positions[i]);
            checkVertex(i, positions[i]);
        }
    } else {
        for (size_t i = 0; i < mesh->positions.size(); ++i) checkVertex(i, mesh->positions[i]);
    }
    for (size_t i = 0; i < mesh->normals.size(); ++i) {
        mesh->normals[i] = normalize(worldFromObject.normal(mesh->normals[i]));
        if (!isFinite(mesh->normals[i]))
            placementKey.fail("the normal of vertex " + std::to_string(i) + " cannot be normalised after the transform");
    }
    if (worldFromObject.swapsHandedness())  // keep the winding's outside outside
        for (size_t i = 0; i < mesh->indices.size(); i += 3) std::swap(mesh->indices[i + 1], mesh->indices[i + 2]);
    mesh->material = material;
    mesh->object = builder.object(object);
    mesh->objectFromWorld = worldFromObject.inverse();
    builder.addGeometry(std::move(mesh));
}

}  // namespace penumbra
