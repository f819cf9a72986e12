// "quad" light: {"corner", "edge_u", "edge_v", "radiance"}; emits radiance L on the side of
// normalize(edge_u × edge_v), and is also geometry seen by camera rays.
#include "geometry/quad_set.h"
#include "lights/quad_light.h"
#include "scene/registry.h"

namespace penumbra {

void parseQuadLight(JsonObject& object, SceneBuilder& builder) {
    const Parallelogram shape = parseParallelogram(object);
    const Color radiance = object.required("radiance").color();
    RenderScene& scene = builder.scene();
    builder.sharedGeometry<QuadSet>("light quads", true).add(shape, uint32_t(scene.lights.size()));
    scene.lights.push_back(std::make_unique<QuadLight>(shape, radiance, builder.settings().lightSampling));
}

}  // namespace penumbra
