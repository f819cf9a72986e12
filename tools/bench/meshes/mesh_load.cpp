// mesh_load READER FILE: loads FILE once with READER and prints "seconds triangles vertices" (the
// load alone, in-process, steady clock). Built by tools/mesh_bench.sh only, out of the CMake build,
// because it links the libraries Penumbra compares itself against (tinyobjloader, assimp), which
// are no dependency of the renderer.
//   penumbra     Penumbra's loadMesh (maps the file; OBJ or PLY by content)
//   tinyobj      tinyobjloader's ObjReader::ParseFromFile (triangulate), its arrays only
//   tinyobj-map  the same plus the (position, normal) → vertex std::map that Penumbra's former
//                OBJ loader built on it: what loading an OBJ cost before this reader
//   assimp       Assimp::Importer::ReadFile with aiProcess_Triangulate (no vertex joining:
//                assimp's OBJ importer then keeps three vertices per triangle)
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <tiny_obj_loader.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "scene/mesh_reader.h"

namespace {

struct Counts {
    size_t triangles = 0, vertices = 0;
};

Counts tinyobjLoad(const std::string& path, bool withMap) {
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(path, config)) throw std::runtime_error(reader.Error());
    Counts counts;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) counts.triangles += shape.mesh.indices.size() / 3;
    counts.vertices = reader.GetAttrib().vertices.size() / 3;
    if (withMap) {
        std::map<std::pair<int, int>, uint32_t> vertexOf;
        std::vector<uint32_t> indices;
        indices.reserve(counts.triangles * 3);
        for (const tinyobj::shape_t& shape : reader.GetShapes())
            for (const tinyobj::index_t& idx : shape.mesh.indices)
                indices.push_back(vertexOf.try_emplace({idx.vertex_index, idx.normal_index}, uint32_t(vertexOf.size())).first->second);
        counts.vertices = vertexOf.size();
    }
    return counts;
}

Counts assimpLoad(const std::string& path) {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
    if (!scene) throw std::runtime_error(importer.GetErrorString());
    Counts counts;
    for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
        counts.triangles += scene->mMeshes[i]->mNumFaces;
        counts.vertices += scene->mMeshes[i]->mNumVertices;
    }
    return counts;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: mesh_load penumbra|tinyobj|tinyobj-map|assimp FILE\n");
        return 2;
    }
    const std::string reader = argv[1], path = argv[2];
    try {
        const auto start = std::chrono::steady_clock::now();
        Counts counts;
        if (reader == "penumbra") {
            const penumbra::TriangleMesh mesh = penumbra::loadMesh(path);
            counts = {mesh.triangleCount(), mesh.positions.size()};
        } else if (reader == "tinyobj" || reader == "tinyobj-map") {
            counts = tinyobjLoad(path, reader == "tinyobj-map");
        } else if (reader == "assimp") {
            counts = assimpLoad(path);
        } else {
            std::fprintf(stderr, "mesh_load: unknown reader %s\n", reader.c_str());
            return 2;
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf("%.4f %zu %zu\n", seconds, counts.triangles, counts.vertices);
        std::fflush(stdout);
        std::_Exit(0);  // the timing is printed; freeing 10^7 triangles is no part of loading
    } catch (const std::exception& e) {
        std::fprintf(stderr, "mesh_load: %s\n", e.what());
        return 1;
    }
}
