#include "geometry/geometry.h"

namespace penumbra {

Bounds3 NativeGeometry::bounds() const {
    const IndexedBuffers b = buffers();
    Bounds3 box;
    for (size_t i = 0; i < b.vertexCount; ++i) box.expand(b.positions[i]);
    return box;
}

Bounds3 AnalyticGeometry::bounds() const {
    Bounds3 box;
    for (uint32_t prim = 0; prim < primitiveCount(); ++prim) box = unite(box, bounds(prim));
    return box;
}

}  // namespace penumbra
