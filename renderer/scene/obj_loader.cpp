#include "scene/obj_loader.h"

#include <tiny_obj_loader.h>

#include <cmath>
#include <map>
#include <utility>

#include "core/error.h"

namespace penumbra {

TriangleMesh loadObj(const std::filesystem::path& file) {
    if (!std::filesystem::is_regular_file(file)) throw Error(file.string() + ": no such file");
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    config.mtl_search_path = file.parent_path().string();
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(file.string(), config)) throw Error(file.string() + ": " + reader.Error());

    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    bool allNormals = true;
    size_t indexCount = 0;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        indexCount += shape.mesh.indices.size();
        for (const tinyobj::index_t& idx : shape.mesh.indices) allNormals = allNormals && idx.normal_index >= 0;
    }
    if (indexCount == 0) throw Error(file.string() + ": the file has no faces");

    TriangleMesh mesh;
    mesh.indices.reserve(indexCount);
    // OBJ indexes positions and normals separately; Embree needs one index per vertex, so
    // each distinct (position, normal) pair becomes one vertex.
    std::map<std::pair<int, int>, uint32_t> vertexOf;
    const size_t positionCount = attrib.vertices.size() / 3, normalCount = attrib.normals.size() / 3;
    for (const tinyobj::shape_t& shape : reader.GetShapes())
        for (const tinyobj::index_t& idx : shape.mesh.indices) {
            const int n = allNormals ? idx.normal_index : -1;
            if (idx.vertex_index < 0 || size_t(idx.vertex_index) >= positionCount || (n >= 0 && size_t(n) >= normalCount))
                throw Error(file.string() + ": a face refers to a vertex or normal that does not exist");
            const auto [it, inserted] = vertexOf.try_emplace({idx.vertex_index, n}, uint32_t(mesh.positions.size()));
            if (inserted) {
                const float* p = &attrib.vertices[3 * size_t(idx.vertex_index)];
                const Vec3 position(p[0], p[1], p[2]);
                if (!isFinite(position)) throw Error(file.string() + ": a vertex position is not a finite number");
                mesh.positions.push_back(position);
                if (n >= 0) {
                    const float* q = &attrib.normals[3 * size_t(n)];
                    mesh.normals.emplace_back(q[0], q[1], q[2]);
                }
            }
            mesh.indices.push_back(it->second);
        }
    return mesh;
}

}  // namespace penumbra
