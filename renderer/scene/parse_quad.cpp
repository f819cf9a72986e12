// "quad" object: {"corner", "edge_u", "edge_v", "material"}; a parallelogram surface,
// native Embree quad geometry. Also the shared parallelogram reader for quad lights.
#include <cmath>

#include "geometry/quad_set.h"
#include "scene/registry.h"

namespace penumbra {

Parallelogram parseParallelogram(JsonObject& object) {
    Parallelogram shape{object.required("corner").vec3(), object.required("edge_u").vec3(), object.required("edge_v").vec3()};
    const float area = shape.area();
    if (!(area > 0) || !std::isfinite(area))
        object.required("edge_v").fail("edge_u × edge_v is zero (parallel or zero-length edges): a quad needs a positive area");
    return shape;
}

void parseQuadObject(JsonObject& object, SceneBuilder& builder) {
    const Parallelogram shape = parseParallelogram(object);
    builder.sharedGeometry<QuadSet>("quads", false).add(shape, builder.material(object));
}

}  // namespace penumbra
