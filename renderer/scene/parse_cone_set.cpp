// "cone_set": cones from .npy columns (scene/bulk_set.h), each checked as a "cone" object is.
#include "geometry/cone.h"
#include "scene/bulk_set.h"

namespace penumbra {

const TypeSpec kConeSetSpec{
    "object", "cone_set", "many analytic cone frustums, one per row of .npy columns",
    join({{BulkSet::column("base", "N×3", "one end of each axis"), BulkSet::column("top", "N×3", "the other ends"),
           BulkSet::column("base_radius", "N", "radius at `base`"), BulkSet::column("top_radius", "N", "radius at `top`"),
           Param::boolean("caps").byDefault(true).means("close every frustum with disks")},
          BulkSet::materialParams(), {rowsNameParam()}}),
    "Each row obeys the rules of a `cone` object; an error names the file and the row."};

void parseConeSetObject(Params& object, SceneBuilder& builder) {
    const BulkSet set(object, builder, {{"base", 3}, {"top", 3}, {"base_radius", 1}, {"top_radius", 1}});
    const BulkSet::Column base = set.columnOf("base"),
                          baseRadius = set.columnOf("base_radius"),
                          top = set.columnOf("top"),
                          topRadius = set.columnOf("top_radius");
    const bool caps = object.boolean("caps");
    AnalyticShapes<Cone>& cones = builder.shapes<Cone>();
    cones.reserve(cones.primitiveCount() + set.size());
    const uint32_t firstObject = builder.objectRows(object, set.size());
    for (size_t i = 0; i < set.size(); ++i) {
        const Cone::Compact c{set.vector(base, i), set.vector(top, i), set.number(baseRadius, i),
                              set.number(topRadius, i), caps};
        const std::string problem = validateCone(c.base, c.top, c.baseRadius, c.topRadius);
        if (!problem.empty()) set.fail(i, problem);
        cones.add(c, set.material(i), firstObject + uint32_t(i));
    }
}

}  // namespace penumbra
