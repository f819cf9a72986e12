// "cylinder_set": cylinders from .npy columns (scene/bulk_set.h), each checked as a "cylinder" is.
#include "geometry/cylinder.h"
#include "scene/bulk_set.h"

namespace penumbra {

const TypeSpec kCylinderSetSpec{
    "object", "cylinder_set", "many analytic cylinders, one per row of .npy columns",
    join({{BulkSet::column("base", "N×3", "one end of each axis"), BulkSet::column("top", "N×3", "the other ends"),
           BulkSet::column("radius", "N", "radii"),
           Param::boolean("caps").byDefault(true).means("close every cylinder with disks")},
          BulkSet::materialParams(), {rowsNameParam()}}),
    "Each row obeys the rules of a `cylinder` object; an error names the file and the row."};

void parseCylinderSetObject(Params& object, SceneBuilder& builder) {
    const BulkSet set(object, builder, {{"base", 3}, {"top", 3}, {"radius", 1}});
    const BulkSet::Column base = set.columnOf("base"),
                          radius = set.columnOf("radius"),
                          top = set.columnOf("top");
    const bool caps = object.boolean("caps");
    AnalyticShapes<Cylinder>& cylinders = builder.shapes<Cylinder>();
    cylinders.reserve(cylinders.primitiveCount() + set.size());
    const uint32_t firstObject = builder.objectRows(object, set.size());
    for (size_t i = 0; i < set.size(); ++i) {
        const Cylinder::Compact c{set.vector(base, i), set.vector(top, i), set.number(radius, i), caps};
        const std::string problem = validateCylinder(c.base, c.top, c.radius);
        if (!problem.empty()) set.fail(i, problem);
        cylinders.add(c, set.material(i), firstObject + uint32_t(i));
    }
}

}  // namespace penumbra
