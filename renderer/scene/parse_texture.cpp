// Procedural textures in the scene file, wherever a material takes a colour or a number, and
// "bump": {"texture": pattern, ...} with the keys of kTextureSpec and of the pattern's own table
// (parse_noise.cpp, parse_marble.cpp, …; the patterns are registry.cpp's patternTypes()).
// Noise values are signed; as a colour, noise maps (n + 1)/2 into the ramp.
#include "core/error.h"
#include "scene/registry.h"

namespace penumbra {

const TypeSpec kTextureSpec{
    "texture", "texture", "a procedural texture, in place of a constant colour or number",
    {Param::custom("texture", "pattern name").required().means("the pattern: `noise`, `turbulence`, `marble`, `wood`, "
                                                             "`checker` (tables below)"),
     Param::number("scale").positive().byDefault(1).means("texture space = scale × object space (bigger: finer features)"),
     Param::object("transform", "transform").defaultIs("identity").means(
         "placed after `scale` (as for meshes), e.g. to orient wood's trunk"),
     Param::custom("colors", "array of ≥ 1 colours in [0, 1]")
         .defaultIs("`[0, 1]`")
         .means("for a colour: the ramp the pattern's value 0…1 picks from, linearly between equally spaced entries"),
     Param::custom("values", "array of ≥ 1 numbers")
         .defaultIs("required for a number")
         .means("for a number: the ramp of values, each within the parameter's range")},
    "Scalar parameters (`exponent`, `ior`) take the same object with `values` instead of `colors`, e.g. "
    "`\"exponent\": {\"texture\": \"noise\", \"scale\": 4, \"values\": [20, 200]}`."};

const TypeSpec kBumpSpec{
    "texture", "bump", "bump mapping of any material by the gradient of a scalar texture",
    {Param::number("amount").byDefault(0.05).means(
        "the surface shades as if displaced by amount × pattern value along its normal (scene units per unit of "
        "pattern value); 0 renders exactly as no bump")},
    "Also takes the texture keys above except `colors` and `values`. The gradient is taken by central differences "
    "of step 1e-3 scene units in the surface's tangent frame (from dpdu). Shading normals never face away from the "
    "viewer; the geometric normal, used for ray offsets, is unchanged."};

Param bumpParam() {
    return Param::object("bump", "bump").defaultIs("none").means("bump mapping (see *Textures and bump mapping*)");
}

namespace {

// What the pattern's value is mapped to: a colour ramp, a ramp of numbers (held as grey
// colours), or nothing (a bump height uses the raw value).
enum class RampKind { Colors, Values, None };

const TypeEntry<PatternParser>& patternEntry(const JsonValue& texture) {
    JsonObject object(texture);
    const JsonValue key = object.required("texture");
    const std::string name = key.string();
    const TypeTable<PatternParser>& table = patternTypes();
    const auto it = table.find(name);
    if (it == table.end()) {
        std::vector<std::string> names;
        for (const auto& entry : table) names.push_back(entry.first);
        std::string list;
        for (const std::string& n : names) list += (list.empty() ? "\"" : ", \"") + n + "\"";
        key.fail("unknown value \"" + excerpt(name) + "\"" + didYouMean(name, names) + "; allowed: " + list);
    }
    return it->second;
}

Transform parsePlacement(Params& texture) {
    Transform placement;
    if (const auto v = texture.value("transform")) placement = parseTransform(*v);
    const float scale = texture.number("scale");
    return placement * Transform::scale(Vec3(scale, scale, scale));
}

// The ramp of a colour ("colors", channels within `colour`'s range) or a number ("values",
// within `number`'s range).
std::vector<Color> parseRamp(Params& texture, RampKind kind, const Param& target) {
    if (kind == RampKind::None) return {Color(0.0f), Color(1.0f)};
    const std::optional<JsonValue> list = texture.value(kind == RampKind::Colors ? "colors" : "values");
    if (!list) {
        if (kind == RampKind::Values) texture.fail("missing required key \"values\"");
        return {Color(0.0f), Color(1.0f)};
    }
    if (list->size() == 0) list->fail(kind == RampKind::Colors ? "needs at least one colour" : "needs at least one value");
    std::vector<Color> ramp;
    for (size_t i = 0; i < list->size(); ++i)
        ramp.push_back(kind == RampKind::Colors ? Params::color(list->at(i), target)
                                                : Color(Params::number(list->at(i), target)));
    return ramp;
}

// Reads a texture object's keys for `target` (a parameter's table row); the caller may read more
// keys (a bump's amount) from `texture` and then finish() it.
std::shared_ptr<const Texture> parseTexture(Params& texture, const TypeEntry<PatternParser>& pattern, RampKind kind,
                                            const Param& target) {
    ParsedPattern parsed = pattern.parse(texture);
    const Transform textureFromObject = parsePlacement(texture);
    std::vector<Color> ramp = parseRamp(texture, kind, target);
    const float rampGain = parsed.signedValue ? 0.5f : 1.0f, rampBias = parsed.signedValue ? 0.5f : 0.0f;
    return std::make_shared<Texture>(std::move(parsed.pattern), textureFromObject, ColorRamp(std::move(ramp)), rampGain,
                                     rampBias);
}

}  // namespace

TexturedColor parseTexturedColor(Params& object, const std::string& key) {
    const Param& row = object.row(key);
    const std::optional<JsonValue> value = object.value(key);
    if (!value) return TexturedColor(Color(row.defaultVector.x, row.defaultVector.y, row.defaultVector.z));
    if (!value->isObject()) return TexturedColor(Params::color(*value, row));
    const TypeEntry<PatternParser>& pattern = patternEntry(*value);
    Params texture(*value, {&kTextureSpec, pattern.spec}, {"values"});
    TexturedColor result(parseTexture(texture, pattern, RampKind::Colors, row));
    texture.finish();
    return result;
}

TexturedScalar parseTexturedScalar(Params& object, const std::string& key) {
    const Param& row = object.row(key);
    const std::optional<JsonValue> value = object.value(key);
    if (!value) return TexturedScalar(float(row.defaultNumber));
    if (!value->isObject()) return TexturedScalar(Params::number(*value, row));
    const TypeEntry<PatternParser>& pattern = patternEntry(*value);
    Params texture(*value, {&kTextureSpec, pattern.spec}, {"colors"});
    TexturedScalar result(parseTexture(texture, pattern, RampKind::Values, row));
    texture.finish();
    return result;
}

std::unique_ptr<BumpMap> parseBump(Params& material) {
    const std::optional<JsonValue> value = material.value("bump");
    if (!value) return nullptr;
    const TypeEntry<PatternParser>& pattern = patternEntry(*value);
    Params bump(*value, {&kTextureSpec, &kBumpSpec, pattern.spec}, {"colors", "values"});
    std::shared_ptr<const Texture> height = parseTexture(bump, pattern, RampKind::None, *kBumpSpec.find("amount"));
    const float amount = bump.number("amount");
    bump.finish();
    return std::make_unique<BumpMap>(std::move(height), amount);
}

}  // namespace penumbra
