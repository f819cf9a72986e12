// The mesh files a "mesh" object reads: PLY when the file starts with a line "ply", else
// Wavefront OBJ (scene/ply_reader.h, scene/obj_reader.h). The file is mapped, not copied, and
// only a regular file is opened (core/file.h): a directory, a FIFO or a device is refused by
// name without blocking. The mesh is in the file's own space; errors are Errors naming the file.
#pragma once

#include <string>

#include "geometry/triangle_mesh.h"

namespace penumbra {

TriangleMesh loadMesh(const std::string& path);

}  // namespace penumbra
