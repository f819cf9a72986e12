// "transform": {"scale": s or [sx,sy,sz], "rotate": {"axis", "degrees"} or a list of them
// (applied in order), "translate": [x,y,z]}; the result is translate · rotate · scale.
// Used to place meshes (worldFromObject) and textures (textureFromObject).
#include "scene/registry.h"

namespace penumbra {

namespace {

Transform parseRotation(const JsonValue& value) {
    JsonObject rotate(value);
    const Vec3 axis = rotate.required("axis").vec3();
    if (!(length(axis) > 0)) rotate.required("axis").fail("the rotation axis must not be zero");
    const float degrees = float(rotate.required("degrees").number());
    rotate.finish();
    return Transform::rotate(degrees, axis);
}

}  // namespace

Transform parseTransform(const JsonValue& value) {
    JsonObject object(value);
    Transform scale, rotation, translation;
    if (const auto s = object.optional("scale")) {
        const Vec3 factors = s->isNumber() ? Vec3(float(s->number()), float(s->number()), float(s->number())) : s->vec3();
        if (factors.x == 0 || factors.y == 0 || factors.z == 0) s->fail("scale factors must not be zero");
        scale = Transform::scale(factors);
    }
    if (const auto r = object.optional("rotate")) {
        if (r->isArray())
            for (size_t i = 0; i < r->size(); ++i) rotation = parseRotation(r->at(i)) * rotation;
        else
            rotation = parseRotation(*r);
    }
    if (const auto t = object.optional("translate")) translation = Transform::translate(t->vec3());
    object.finish();
    return translation * rotation * scale;
}

}  // namespace penumbra
