// "disk_set": disks from .npy columns (scene/bulk_set.h), each checked as a "disk" is.
#include "geometry/disk.h"
#include "scene/bulk_set.h"

namespace penumbra {

const TypeSpec kDiskSetSpec{
    "object", "disk_set", "many analytic disks, one per row of .npy columns",
    join({{BulkSet::column("center", "N×3", "centres"), BulkSet::column("normal", "N×3", "normals, not zero"),
           BulkSet::column("radius", "N", "radii")},
          BulkSet::materialParams(), {rowsNameParam()}}),
    "Each row obeys the rules of a `disk` object; an error names the file and the row."};

void parseDiskSetObject(Params& object, SceneBuilder& builder) {
    const BulkSet set(object, builder, {{"center", 3}, {"normal", 3}, {"radius", 1}});
    const BulkSet::Column center = set.columnOf("center"),
                          normal = set.columnOf("normal"),
                          radius = set.columnOf("radius");
    AnalyticShapes<Disk>& disks = builder.shapes<Disk>();
    disks.reserve(disks.primitiveCount() + set.size());
    const uint32_t firstObject = builder.objectRows(object, set.size());
    for (size_t i = 0; i < set.size(); ++i) {
        const Disk::Compact d{set.vector(center, i), set.vector(normal, i), set.number(radius, i)};
        const std::string problem = validateDisk(d.centre, d.normal, d.radius);
        if (!problem.empty()) set.fail(i, problem);
        disks.add(d, set.material(i), firstObject + uint32_t(i));
    }
}

}  // namespace penumbra
