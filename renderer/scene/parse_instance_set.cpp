// "instance_set": one prototype placed by every row of an .npy matrix column (scene/bulk_set.h).
#include "scene/bulk_set.h"

namespace penumbra {

const TypeSpec kInstanceSetSpec{
    "object", "instance_set", "a prototype placed many times, one placement per row of an .npy column",
    {Param::string("prototype").required().means("name from `prototypes`"),
     BulkSet::column("matrix", "N×12", "each placement as the rows of (M | t), as `instance`'s `matrix`"),
     Param::string("name")
         .defaultIs("`\"instance_set_<index>\"` (its place in `objects`)")
         .means("the set's name for `crypto_object`: row r's objects are `<name>[r]/<object>`; no `/`, `[` or `]`, "
                "unique among the scene's objects")},
    "Each row obeys the rules of an `instance`; an error names the file and the row."};

void parseInstanceSetObject(Params& object, SceneBuilder& builder) {
    InstanceSet& instances = instancesOf(object, builder);
    const BulkSet set(object, builder, {{"matrix", 12}}, BulkSet::Materials::None);
    const BulkSet::Column matrix = set.columnOf("matrix");
    instances.reserve(instances.primitiveCount() + set.size());
    const uint32_t firstObject = builder.instanceRowsObjects(object, instances, set.size());
    const uint32_t perRow = uint32_t(instances.prototype().objects.size());
    std::array<float, 12> rows;
    for (size_t i = 0; i < set.size(); ++i) {
        set.row(matrix, i, rows.data());
        const std::string problem = addPlacement(instances, rows, firstObject + uint32_t(i) * perRow);
        if (!problem.empty()) set.fail(i, problem);
    }
}

}  // namespace penumbra
