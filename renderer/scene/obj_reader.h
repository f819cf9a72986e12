// A strict Wavefront OBJ reader for triangle meshes, in the file's own (object) space.
// Read: `v x y z` (optionally w, or r g b, which are checked and ignored), `vn x y z`, and
// `f` with 1-based or negative (relative) indices in the forms v, v/vt, v//vn and v/vt/vn;
// polygons are triangulated (polygon_triangles.h). Ignored: o, g, s, usemtl, mtllib, vt, vp, l,
// p, a few display attributes, and comments (# to the end of the line). Each distinct
// (position, normal) pair becomes one vertex, numbered in order of first use; vertex normals
// are kept when every face corner has one. An index must refer to a vertex, normal or texture
// coordinate defined on an earlier line.
// Everything else is an Error "name:line:column: what": an unknown statement, a malformed or
// non-finite number or one outside the float range, an index that is 0 or out of range, a face
// with fewer than three corners, a zero normal, no faces at all.
#pragma once

#include <string>
#include <string_view>

#include "geometry/triangle_mesh.h"

namespace penumbra {

// `text` is the file's contents; `name` names it in messages.
TriangleMesh parseObj(std::string_view text, const std::string& name);

}  // namespace penumbra
