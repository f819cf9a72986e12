// "sphere_set": spheres from .npy columns (scene/bulk_set.h), each checked as a "sphere" is.
#include "geometry/sphere.h"
#include "scene/bulk_set.h"

namespace penumbra {

const TypeSpec kSphereSetSpec{
    "object", "sphere_set", "many analytic spheres, one per row of .npy columns",
    join({{BulkSet::column("center", "N×3", "centres"), BulkSet::column("radius", "N", "radii")},
          BulkSet::materialParams(),
          {rowsNameParam()}}),
    "Each row obeys the rules of a `sphere` object; an error names the file and the row."};

void parseSphereSetObject(Params& object, SceneBuilder& builder) {
    const BulkSet set(object, builder, {{"center", 3}, {"radius", 1}});
    const BulkSet::Column center = set.columnOf("center"), radius = set.columnOf("radius");
    AnalyticShapes<Sphere>& spheres = builder.shapes<Sphere>();
    spheres.reserve(spheres.primitiveCount() + set.size());
    const uint32_t firstObject = builder.objectRows(object, set.size());
    for (size_t i = 0; i < set.size(); ++i) {
        const Sphere::Compact s{set.vector(center, i), set.number(radius, i)};
        const std::string problem = validateSphere(s.centre, s.radius);
        if (!problem.empty()) set.fail(i, problem);
        spheres.add(s, set.material(i), firstObject + uint32_t(i));
    }
}

}  // namespace penumbra
