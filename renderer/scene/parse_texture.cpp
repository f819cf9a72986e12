// Procedural textures in the scene file, wherever a material takes a colour, and "bump":
//   {"texture": "noise" | "turbulence" | "marble" | "wood" | "checker",
//    "scale": s (1; texture space = s · object space, then "transform"), "transform": {...},
//    "colors": [c0, c1, ...] (ramp; default [0, 1] grey), "seed": n (0),
//    "interpolation": "gradient" | "cosine" (gradient: Perlin noise; cosine: the seed's value noise),
//    "octaves" (4), "persistence" (0.5), "frequency" (1), "amplitude" (1),
//    "turbulence": T (marble 0.25, wood 0.25), "ring_frequency": F (wood, 4)}
// Noise values are signed; as a colour, noise maps (n + 1)/2 into the ramp.
// A scalar parameter (an exponent, an index of refraction) takes the same object with
// "values": [v0, v1, ...] (a ramp of numbers within the parameter's range) instead of "colors".
// "bump": the same keys (no "colors") plus "amount": the height scale (scene units per unit of
// texture value, default 0.05).
#include "scene/registry.h"
#include "textures/checker_pattern.h"
#include "textures/marble_pattern.h"
#include "textures/noise_pattern.h"
#include "textures/wood_pattern.h"

namespace penumbra {

namespace {

FbmParams parseFbm(JsonObject& object) {
    FbmParams fbm;
    if (const auto v = object.optional("octaves")) fbm.octaves = int(v->integer(1, Fbm::kMaxOctaves));
    if (const auto v = object.optional("persistence")) {
        fbm.persistence = float(v->nonNegativeNumber());
        if (fbm.persistence > 1) v->fail("persistence must be in [0, 1]");
    }
    if (const auto v = object.optional("frequency")) fbm.frequency = float(v->positiveNumber());
    if (const auto v = object.optional("amplitude")) fbm.amplitude = float(v->number());
    return fbm;
}

template <typename Params>
void parseNoiseBasis(JsonObject& object, Params& params) {
    if (const auto v = object.optional("seed")) params.seed = v->unsignedInteger();
    if (const auto v = object.optional("interpolation"))
        params.interpolation = v->choice({"gradient", "cosine"}) == "cosine" ? Interpolation::Cosine : Interpolation::Quintic;
    params.fbm = parseFbm(object);
}

struct ParsedPattern {
    std::unique_ptr<Pattern> pattern;
    bool signedValue = false;  // noise: values in [-bound, bound]
};

ParsedPattern parsePattern(JsonObject& object) {
    const JsonValue typeKey = object.required("texture");
    const std::string type = typeKey.choice({"noise", "turbulence", "marble", "wood", "checker"});
    if (type == "noise" || type == "turbulence") {
        NoisePatternParams params;
        parseNoiseBasis(object, params);
        params.turbulence = type == "turbulence";
        checkShape(object, validateNoisePattern(params));
        return {std::make_unique<NoisePattern>(params), type == "noise"};
    }
    if (type == "marble") {
        MarbleParams params;
        parseNoiseBasis(object, params);
        if (const auto v = object.optional("turbulence")) params.turbulence = float(v->nonNegativeNumber());
        checkShape(object, validateMarble(params));
        return {std::make_unique<MarblePattern>(params), false};
    }
    if (type == "wood") {
        WoodParams params;
        parseNoiseBasis(object, params);
        if (const auto v = object.optional("turbulence")) params.turbulence = float(v->nonNegativeNumber());
        if (const auto v = object.optional("ring_frequency")) params.ringFrequency = float(v->positiveNumber());
        checkShape(object, validateWood(params));
        return {std::make_unique<WoodPattern>(params), false};
    }
    return {std::make_unique<CheckerPattern>(), false};
}

Transform parseTexturePlacement(JsonObject& object) {
    Transform placement;
    if (const auto v = object.optional("transform")) placement = parseTransform(*v);
    const auto scaleKey = object.optional("scale");
    const float scale = scaleKey ? float(scaleKey->positiveNumber()) : 1.0f;
    return placement * Transform::scale(Vec3(scale, scale, scale));
}

// What the pattern's value is mapped to: a colour ramp, a ramp of numbers (held as grey
// colours), or nothing (a bump height uses the raw value).
enum class RampKind { Colors, Values, None };

struct ValueRange {
    double lo, hi;
};

// Reads the texture keys of `object`; the caller may read more keys and then finish() it.
std::shared_ptr<const Texture> parseTexture(JsonObject& object, RampKind kind, float maxColor, ValueRange range = {0, 1}) {
    ParsedPattern parsed = parsePattern(object);
    const Transform textureFromObject = parseTexturePlacement(object);
    std::vector<Color> colors = {Color(0.0f), Color(1.0f)};
    if (kind == RampKind::Colors) {
        if (const auto list = object.optional("colors")) {
            colors.clear();
            if (list->size() == 0) list->fail("needs at least one colour");
            for (size_t i = 0; i < list->size(); ++i) colors.push_back(list->at(i).color(maxColor));
        }
    } else if (kind == RampKind::Values) {
        const JsonValue list = object.required("values");
        if (list.size() == 0) list.fail("needs at least one value");
        colors.clear();
        for (size_t i = 0; i < list.size(); ++i) {
            const double v = list.at(i).number();
            if (v < range.lo || v > range.hi)
                list.at(i).fail("must be in [" + std::to_string(range.lo) + ", " + std::to_string(range.hi) + "]");
            colors.push_back(Color(float(v)));
        }
    }
    const float rampGain = parsed.signedValue ? 0.5f : 1.0f, rampBias = parsed.signedValue ? 0.5f : 0.0f;
    return std::make_shared<Texture>(std::move(parsed.pattern), textureFromObject, ColorRamp(std::move(colors)),
                                     rampGain, rampBias);
}

}  // namespace

TexturedColor parseTexturedColor(JsonObject& object, const std::string& key, const Color& fallback, float maxValue) {
    const std::optional<JsonValue> value = object.optional(key);
    if (!value) return TexturedColor(fallback);
    if (value->isObject()) {
        JsonObject texture(*value);
        TexturedColor result(parseTexture(texture, RampKind::Colors, maxValue));
        texture.finish();
        return result;
    }
    return TexturedColor(value->color(maxValue));
}

TexturedScalar parseTexturedScalar(JsonObject& object, const std::string& key, float fallback, double lo, double hi) {
    const std::optional<JsonValue> value = object.optional(key);
    if (!value) return TexturedScalar(fallback);
    if (value->isObject()) {
        JsonObject texture(*value);
        TexturedScalar result(parseTexture(texture, RampKind::Values, 1.0f, {lo, hi}));
        texture.finish();
        return result;
    }
    const double v = value->number();
    if (v < lo || v > hi) value->fail("must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return TexturedScalar(float(v));
}

std::unique_ptr<BumpMap> parseBump(JsonObject& material) {
    const std::optional<JsonValue> value = material.optional("bump");
    if (!value) return nullptr;
    JsonObject bump(*value);
    std::shared_ptr<const Texture> height = parseTexture(bump, RampKind::None, 1.0f);
    const auto amountKey = bump.optional("amount");
    const float amount = amountKey ? float(amountKey->number()) : 0.05f;
    bump.finish();
    return std::make_unique<BumpMap>(std::move(height), amount);
}

}  // namespace penumbra
