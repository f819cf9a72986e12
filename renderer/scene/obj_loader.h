// Reads a Wavefront OBJ file into a TriangleMesh (object space): polygons are triangulated,
// vertex normals are kept when every face has them. Throws Error with the file and the
// loader's message on failure (missing file, syntax, empty mesh, bad indices).
#pragma once

#include <filesystem>

#include "geometry/triangle_mesh.h"

namespace penumbra {

TriangleMesh loadObj(const std::filesystem::path& file);

}  // namespace penumbra
