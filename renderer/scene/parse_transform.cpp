// "transform": translate · rotate · scale; places meshes (worldFromObject) and textures
// (textureFromObject).
#include "scene/registry.h"

namespace penumbra {

const TypeSpec kTransformSpec{
    "section", "transform", "placement of a mesh or a texture: scaled, then rotated, then translated",
    {Param::custom("scale", "number or vector").defaultIs("1").means("scale factors (one for all axes, or per axis); not zero"),
     Param::custom("rotate", "object (`transform.rotate`) or an array of them")
         .defaultIs("none")
         .means("rotations, applied in order"),
     Param::vector("translate").byDefault(Vec3(0, 0, 0)).means("translation")},
    "A mirroring scale keeps mesh normals outward."};

const TypeSpec kRotateSpec{"section", "transform.rotate", "one rotation, right-handed",
                           {Param::vector("axis").required().means("rotation axis; not zero"),
                            Param::number("degrees").required().means("angle, degrees")}};

namespace {

Transform parseRotation(const JsonValue& value) {
    Params rotate(value, {&kRotateSpec});
    const Vec3 axis = rotate.vector("axis");
    if (!(length(axis) > 0)) rotate.value("axis")->fail("the rotation axis must not be zero");
    const float degrees = rotate.number("degrees");
    rotate.finish();
    return Transform::rotate(degrees, axis);
}

}  // namespace

Transform parseTransform(const JsonValue& value) {
    Params object(value, {&kTransformSpec});
    Transform scale, rotation, translation;
    if (const auto s = object.value("scale")) {
        const float k = s->isNumber() ? checkedFloat(*s, s->number(), "a non-zero number") : 0;
        const Vec3 factors = s->isNumber() ? Vec3(k, k, k) : Params::vector(*s);
        if (factors.x == 0 || factors.y == 0 || factors.z == 0) s->fail("scale factors must not be zero");
        scale = Transform::scale(factors);
    }
    if (const auto r = object.value("rotate")) {
        if (r->isArray())
            for (size_t i = 0; i < r->size(); ++i) rotation = parseRotation(r->at(i)) * rotation;
        else
            rotation = parseRotation(*r);
    }
    if (object.has("translate")) translation = Transform::translate(object.vector("translate"));
    object.finish();
    return translation * rotation * scale;
}

}  // namespace penumbra
