// "quad" light: emits radiance L on the side of normalize(edge_u × edge_v), and is also
// geometry seen by camera rays.
#include "geometry/quad_set.h"
#include "lights/quad_light.h"
#include "scene/registry.h"

namespace penumbra {

const TypeSpec kQuadLightSpec{
    "light", "quad", "parallelogram area light",
    join({parallelogramParams(),
          {Param::color("radiance").required().means("emitted radiance L, W·sr⁻¹·m⁻²"), lightGroupParam()}}),
    "Emits on the side of `normalize(edge_u × edge_v)` only. It is Embree geometry: camera rays see it (its back "
    "is black). Lights do not cast shadows (shadow rays ignore them, as in Cycles), so a light never shadows "
    "itself or another light."};

void parseQuadLight(Params& object, SceneBuilder& builder) {
    const Parallelogram shape = parseParallelogram(object);
    const Color radiance = object.color("radiance");
    RenderScene& scene = builder.scene();
    builder.sharedGeometry<QuadSet>("light quads", true).add(shape, uint32_t(scene.lights.size()));
    builder.addLight(object, "quad", std::make_unique<QuadLight>(shape, radiance, builder.settings().lightSampling));
}

}  // namespace penumbra
