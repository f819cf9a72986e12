// A PLY reader for triangle meshes, in the file's own (object) space (the header: ply_header.h;
// the body, ASCII or binary of either byte order: ply_body.h). Read: element "vertex" with
// scalar properties x, y, z of any type and optionally nx, ny, nz (all three), and element
// "face" with a list property "vertex_indices" (or "vertex_index") of integer indices; faces
// are triangulated as OBJ's are (polygon_triangles.h). Other elements and properties, lists
// included, are read past. Vertices keep the file's order. Every value is checked: a position
// or normal that is not finite as a float, a zero normal, an index outside the vertex element,
// a face of fewer than three corners, a negative or oversized list count, a file shorter or
// longer than its header's counts say — each an Error naming the element and row (ASCII:
// "name:line:column: face 7: …"; binary: "name: face 7 (byte 1234): …").
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "geometry/triangle_mesh.h"

namespace penumbra {

// `bytes` is the whole file; `name` names it in messages. With `mapping`, what keeps `bytes`
// alive, vertex rows of float x y z alone that lie 4-byte aligned in host byte order (and are
// followed by 12 bytes more of the file, for Embree's 16-byte loads) are not copied: the mesh's
// positions view them where they lie (vertex_array.h) and keep `mapping`.
TriangleMesh parsePly(std::string_view bytes, const std::string& name, std::shared_ptr<const void> mapping = nullptr);

}  // namespace penumbra
