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
                         join({parallelogramParams(), {materialParam(), objectNameParam()}}),
                         "Its outside (for glass) is the side of `edge_u × edge_v`."};

Parallelogram parseParallelogram(Params& object) {
    Parallelogram shape{object.vector("corner"), object.vector("edge_u"), object.vector("edge_v")};
    for (int i = 0; i < 4; ++i)
        if (!(maxComponent(abs(shape.vertex(i))) <= kLargestSceneCoordinate))
            object.value("corner")->fail("a corner of the quad (corner + edge_u + edge_v …) is beyond ±1.8e18, the "
                                         "largest coordinate Embree handles");
    const float area = shape.area();
    if (!std::isfinite(area))
        object.value("edge_v")->fail("|edge_u × edge_v|, the quad's area, is too large for a float (at most 3.4e38)");
    if (!(area > 0))
        object.value("edge_v")->fail("edge_u × edge_v is zero (parallel or zero-length edges): a quad needs a positive area");
    return shape;
}

void parseQuadObject(Params& object, SceneBuilder& builder) {
    const Parallelogram shape = parseParallelogram(object);
    builder.sharedGeometry<QuadSet>("quads", false).add(shape, builder.material(object), builder.object(object));
}

}  // namespace penumbra
