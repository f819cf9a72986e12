// Matrix3: a 3×3 linear map stored by rows; apply(v) = (row0·v, row1·v, row2·v). Used for the
// linear part of object-from-world maps of surface points (for textures and bump mapping).
#pragma once

#include "math/vec3.h"

namespace penumbra {

struct Matrix3 {
    Vec3 rows[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

    Vec3 apply(const Vec3& v) const { return {dot(rows[0], v), dot(rows[1], v), dot(rows[2], v)}; }
    // Mᵀ·v: takes a gradient back through the map (∇(f∘M) = Mᵀ·∇f).
    Vec3 applyTranspose(const Vec3& v) const { return rows[0] * v.x + rows[1] * v.y + rows[2] * v.z; }
};

}  // namespace penumbra
