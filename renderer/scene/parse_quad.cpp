// "quad" object: a parallelogram surface, native Embree quad geometry. Also the shared
// parallelogram reader for quad lights.
#include <cmath>

#include "geometry/quad_set.h"
#include "scene/registry.h"

namespace penumbra {

std::vector<Param> parallelogramParams() {
    return {Param::vector("corner").required().means("one corner"),
            Param::vector("edge_u").required().means("the first edge from `corner`"),
            Param::vector("edge_v").required().means("the second edge from `corner`; `edge_u × edge_v` must be non-zero")};
}

const TypeSpec kQuadSpec{"object", "quad", "parallelogram surface (native Embree quad)",
                         join({parallelogramParams(), {materialParam()}}),
                         "Its outside (for glass) is the side of `edge_u × edge_v`."};

Parallelogram parseParallelogram(Params& object) {
    Parallelogram shape{object.vector("corner"), object.vector("edge_u"), object.vector("edge_v")};
    const float area = shape.area();
    if (!(area > 0) || !std::isfinite(area))
        object.value("edge_v")->fail("edge_u × edge_v is zero (parallel or zero-length edges): a quad needs a positive area");
    return shape;
}

void parseQuadObject(Params& object, SceneBuilder& builder) {
    const Parallelogram shape = parseParallelogram(object);
    builder.sharedGeometry<QuadSet>("quads", false).add(shape, builder.material(object));
}

}  // namespace penumbra
