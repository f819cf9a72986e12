// "instance": one placed copy of a prototype (geometry/instance_set.h).
#include "scene/registry.h"

namespace penumbra {

const TypeSpec kInstanceSpec{
    "object", "instance", "a prototype placed once more (instancing: its geometry is stored once)",
    {Param::string("prototype").required().means("name from `prototypes`"),
     Param::object("transform", "transform").defaultIs("identity").means("placement: prototype space → world"),
     Param::custom("matrix", "array of 12 numbers")
         .defaultIs("none")
         .means("the placement as the rows of (M | t), M 3×3 and t the translation — instead of `transform`"),
     Param::string("name")
         .defaultIs("`\"<prototype>_<n>\"`, n its number among the prototype's instances")
         .means("instance name for `crypto_object`: the prototype's objects are `<name>/<object>`; no `/`, `[` or `]`, "
                "unique among the scene's objects")},
    "Materials and textures are the prototype's, textures in its object space. M must be invertible with "
    "‖M‖·‖M⁻¹‖ ≤ 10⁶. An identity placement renders bit for bit as the prototype's objects placed directly."};

InstanceSet& instancesOf(Params& object, SceneBuilder& builder) {
    const JsonValue name = *object.value("prototype");
    if (const Prototype* inside = builder.prototype())
        object.fail("prototype \"" + excerpt(inside->name) +
                    "\" cannot hold instances: instancing is one level deep (place the inner prototype's objects "
                    "in it directly, or instance both from the top level)");
    const Prototype& prototype = builder.prototypeNamed(name);
    return builder.sharedGeometry<InstanceSet>("instances of " + prototype.name, prototype);
}

std::string addPlacement(InstanceSet& set, const std::array<float, 12>& rows, uint32_t firstObject) {
    std::string problem;
    const std::optional<Placement> placement = Placement::fromRows(rows, problem);
    if (!placement) return problem;
    const Bounds3 box = placement->boundsToWorld(set.prototype().bounds);
    if (!box.isEmpty() && !(isFinite(box.lo) && isFinite(box.hi)))
        return "the placed prototype reaches beyond float range (its bounds overflow)";
    set.add(*placement, firstObject);
    return {};
}

void parseInstanceObject(Params& object, SceneBuilder& builder) {
    InstanceSet& set = instancesOf(object, builder);
    const std::optional<JsonValue> transform = object.value("transform");
    const std::optional<JsonValue> matrix = object.value("matrix");
    if (transform && matrix) object.fail("give either \"transform\" or \"matrix\", not both");
    std::array<float, 12> rows = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
    if (transform) {
        const Mat4 m = parseTransform(*transform).matrix();
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) rows[4 * r + c] = m.m[r][c];
    } else if (matrix) {
        if (!matrix->isArray() || matrix->size() != 12)
            matrix->fail("expected an array of 12 numbers (the rows of (M | t)), got " + matrix->brief());
        for (size_t i = 0; i < 12; ++i) {
            const JsonValue x = matrix->at(i);
            rows[i] = checkedFloat(x, x.number(), "a number");
        }
    }
    const std::string problem = addPlacement(set, rows, builder.instanceObjects(object, set));
    if (!problem.empty()) (transform ? *transform : matrix ? *matrix : *object.value("prototype")).fail(problem);
}

}  // namespace penumbra
