// "render": sampling settings (RenderSettings in render_scene.h), with its two nested objects.
#include "scene/registry.h"
#include "scene/sections.h"

namespace penumbra {

namespace {

}  // namespace

const TypeSpec kRenderSpec{
    "section", "render", "sampling settings",
    {Param::integer("spp").within(1, 1 << 20).byDefault(16).means(
         "camera samples per pixel, laid out as an nx × ny grid of jittered strata with nx = ⌊√spp⌋, "
         "ny = ⌈spp / nx⌉, so the count used is nx·ny ≥ spp (16 → 4×4, 8 → 2×4, 10 → 3×4); box filter"),
     Param::custom("spp_split", "`[k, K]` integers, 0 ≤ k < K ≤ spp")
         .defaultIs("all samples")
         .means("render only part k of K of the pixel samples: of the n = nx·ny samples above, those numbered "
                "⌊k·n/K⌋ … ⌊(k+1)·n/K⌋ − 1, each as the whole render takes it (`penumbra --spp-split k/K`); "
                "`penumbra merge` averages the K parts. Not with `adaptive`"),
     Param::integer("max_depth").within(0, 1000).byDefault(8).means(
         "maximum number of specular bounces (mirror reflection, refraction) a path follows; 0: direct light only"),
     Param::number("throughput_cutoff").atLeast(0).byDefault(1e-3).means(
         "a specular path whose weight (largest channel of the product of reflectances/transmittances so far) falls "
         "below this is not traced further"),
     Param::integer("specular_splits").within(0, 16).byDefault(8).means(
         "glass hits along a path that follow both reflection and refraction; past them a path follows one of the "
         "two, picked with probability proportional to its weight and weighted by 1/probability (unbiased, noisier "
         "where it applies), so work grows linearly with `max_depth`, not as 2^`max_depth`; with `max_depth` ≤ this "
         "it never applies"),
     Param::integer("seed").atLeast(0).byDefault(0).means(
         "random seed; every random number is a function of (pixel, sample, dimension, seed)"),
     Param::integer("tile_size").within(1, 1024).byDefault(16).means(
         "tile edge in pixels; tiles render in parallel; does not change the image"),
     Param::choice("tile_order", {"scanline", "spiral", "morton", "hilbert", "cost"})
         .byDefault("scanline")
         .means("the order tiles start in: rows from the top-left, a spiral out from the centre, the Z-order or "
                "Hilbert curve, or `cost`: the most expensive first, from a pre-pass of 1 sample at 1/16 of the pixels; "
                "does not change the image"),
     Param::choice("partitioner", {"simple", "auto", "static", "queue"})
         .byDefault("simple")
         .means("how tiles reach the threads: TBB's `parallel_for` with its simple (one task per tile, work "
                "stealing), auto or static partitioner, or `queue`: each thread takes the next tile of the order "
                "from one shared counter; does not change the image"),
     Param::object("shadow_samples", "render.shadow_samples").defaultIs("see below").means(
         "adaptive soft-shadow sampling of quad lights"),
     Param::choice("light_sampling", {"area", "solid_angle"})
         .byDefault("area")
         .means("how shadow-ray targets are picked on quad lights: uniformly by area, or uniformly in the solid angle "
                "the light subtends (Ureña et al. 2013; rectangles only, parallelograms fall back to area)"),
     Param::choice("estimator", {"monte_carlo", "ratio"})
         .byDefault("monte_carlo")
         .means("`ratio`: Heitz et al. 2018 — each lobe's unshadowed light from a quad light in closed form "
                "(Lambert's polygon formula for the diffuse lobe, Arvo's moment for the Phong lobe) times the "
                "visibility the shadow rays measure for it; noise-free where fully lit or in umbra, consistent (bias "
                "measured in `tests/render/adaptive_test.cpp`)"),
     Param::choice("camera_sampling", {"stratified", "sobol"})
         .byDefault("sobol")
         .means("camera-sample pattern inside the pixel: jittered strata of a grid laid out for `spp`, or "
                "Owen-scrambled Sobol′ points (their index shuffled per pixel), every prefix of which is stratified; "
                "Sobol′ needed 0.66–0.92× the grid's spp to relMSE 1e-3 and 1e-4 on six scenes "
                "(tools/reports/camera_sampling.md)"),
     Param::object("adaptive", "render.adaptive").defaultIs("off").means("adaptive anti-aliasing, below"),
     Param::number("target_error").positive().atMost(1).defaultIs("none: render `spp` samples").means(
         "render until the image's relMSE, mean over pixels and R, G, B of (x − r)²/(r² + 0.01) against the "
         "converged image r, is estimated at or below this (1e-3: noise hard to see; 1e-4: hardly measurable). "
         "Each pixel's samples alternate between two decorrelated halves; a pilot of 4 samples per pixel, then "
         "rounds whose spp is predicted from the halves' difference (E[(a − b)²]/4 is the variance of their mean) "
         "until the estimate reaches the target or `max_spp`; every sample counts in the image, which stays unbiased. "
         "`spp` is not used (a scene's own spp is a fixed render's). Renders with "
         "Owen-scrambled Sobol′ camera samples (`camera_sampling` may not be `stratified`) and the default 8 shadow "
         "rays per quad light per camera sample, which need the fewest instructions to 1e-3 and 1e-4 with them "
         "(tools/reports/target_error.md; 4 rays take 0.93–1.08× at 1e-3, 1.06–3.0× at 1e-4). Not with `adaptive`, `spp_split`, `shadow_samples.reuse` or `--resume` "
         "(an interrupted render writes its partial image, no checkpoint), nor with the compositing AOVs"),
     Param::integer("max_spp").within(2, 1 << 20).byDefault(4096).means(
         "with `target_error`: the most camera samples per pixel it may take (rounded down to even)"),
     Param::choice("shape_storage", {"auto", "compact", "expanded"})
         .byDefault("auto")
         .means("how analytic shapes are kept: as given (a cone in 36 bytes, its double-precision frame rebuilt "
                "for every ray test), expanded (160 bytes, nothing rebuilt), or `auto`: expanded for up to 65536 "
                "shapes of a type, compact above; the image is the same either way")}};

const TypeSpec kAdaptiveSpec{
    "section", "render.adaptive", "adaptive anti-aliasing",
    {Param::integer("max_spp").within(1, 1 << 20).byDefault(256).means("upper limit per pixel"),
     Param::number("target_error").positive().byDefault(0.02).means("relative standard error to reach")},
    "When present, each pixel takes rounds of `spp` camera samples until the standard error of its luminance is "
    "at most `target_error` × its mean (or 1e-3 absolute), or `max_spp` samples: more samples only where the "
    "pixel's samples disagree (edges, penumbrae, textures)."};

const TypeSpec kShadowSamplesSpec{
    "section", "render.shadow_samples", "soft-shadow rays per quad light",
    {Param::integer("min").within(1, 1 << 16).byDefault(8).means(
         "shadow rays per quad light per shading point when the pilot agrees (rounded up to even)"),
     Param::integer("max").within(1, 1 << 16).byDefault(8).means(
         "shadow rays where the pilot disagrees, i.e. in the penumbra (rounded up to even); at least `min`"),
     Param::number("tolerance").atLeast(0).byDefault(0.05).means(
         "the seed's criterion: more rays where `(max − min)/(max + min)` of the light reaching the point exceeds "
         "this on any of R, G, B"),
     Param::choice("stratification", {"sample", "pixel"})
         .byDefault("pixel")
         .means("`sample`: each camera sample's shadow rays stratify the light on their own; `pixel`: a pixel's "
                "camera samples share one stratification (sample s takes points s·max/2 … of the pixel's "
                "Owen-scrambled Sobol′ streams), so its N samples × M rays cover the light as N·M stratified "
                "points; only with a fixed count (`min` = `max`): under the adaptive rule each sample "
                "stratifies on its own; unbiased either way"),
     Param::integer("specular").within(1, 1 << 16).defaultIs("`min` … `max`").means(
         "a fixed count of shadow rays per quad light at hits reached through a mirror reflection or a "
         "refraction (rounded up to even); such a path's weight is lower, so fewer rays cost less error"),
     Param::number("reuse").within(1e-3, 1).byDefault(1).means(
         "per-pixel visibility reuse: once `reuse_after` camera samples of a pixel whose first hit is the same "
         "primitive all found a quad light fully visible (or all fully hidden), each later one traces that "
         "light's rays with this probability and otherwise takes its unshadowed estimate (or 0); a traced one "
         "adds its shadowed part weighted by 1/probability, so the estimate stays unbiased (a control variate "
         "with Russian roulette); a pixel that once sees the light partly hidden there traces every sample; 1: off"),
     Param::integer("reuse_after").within(1, 1 << 20).byDefault(2).means(
         "the camera samples that must agree before `reuse` applies")}};

namespace {

void parseAdaptive(const JsonValue& value, AdaptiveSampling& out) {
    Params a(value, {&kAdaptiveSpec});
    out.enabled = true;
    out.maxSpp = int(a.integer("max_spp"));
    out.targetError = a.number("target_error");
    a.finish();
}

void parseShadowSamples(const JsonValue& value, ShadowSampling& out) {
    Params s(value, {&kShadowSamplesSpec});
    // Rounded up to even: the estimator splits samples into two equal streams.
    auto even = [](long long n) { return int(n + (n & 1)); };
    out.minSamples = even(s.integer("min"));
    out.maxSamples = even(s.integer("max"));
    out.tolerance = s.number("tolerance");
    out.pixelStratified = s.choice("stratification") == "pixel";
    out.reuseProbability = s.number("reuse");
    out.reuseAfter = int(s.integer("reuse_after"));
    if (const auto v = s.value("specular")) out.specularSamples = even(Params::integer(*v, s.row("specular")));
    if (out.maxSamples < out.minSamples) {
        const std::optional<JsonValue> max = s.value("max");
        const std::string what =
            "max (" + std::to_string(out.maxSamples) + ") must be >= min (" + std::to_string(out.minSamples) + ")";
        if (max) max->fail(what);
        s.fail(what);
    }
    s.finish();
}

}  // namespace

namespace {

// render.target_error: checks what it cannot be combined with and picks the camera sampling it
// renders with (after the other keys are read).
void parseTargetError(Params& render, RenderSettings& r) {
    const auto v = render.value("target_error");
    if (!v) {
        if (const auto max = render.value("max_spp")) max->fail("max_spp applies only with render.target_error");
        return;
    }
    r.targetError = render.number("target_error");
    r.spp = int(render.integer("max_spp"));
    if (render.value("adaptive")) v->fail("target_error cannot be combined with render.adaptive");
    if (render.value("spp_split")) v->fail("target_error cannot be combined with render.spp_split");
    // Strata are laid out for a known spp; the rounds need samples whose every prefix is stratified.
    if (const auto sampling = render.value("camera_sampling"); sampling && r.cameraSampling != CameraSampling::Sobol)
        sampling->fail("target_error renders with camera_sampling \"sobol\" (its rounds need every prefix of a "
                       "pixel's samples stratified); leave camera_sampling out");
    r.cameraSampling = CameraSampling::Sobol;
    // Reuse shares what a pixel's samples found between them, so the halves would not be independent.
    if (r.shadow.reuseProbability < 1)
        v->fail("target_error cannot be combined with render.shadow_samples.reuse (the two halves of a pixel's "
                "samples must not share what they found)");
}

}  // namespace

void parseRender(Params& render, RenderSettings& r) {
    r.spp = int(render.integer("spp"));
    r.maxDepth = int(render.integer("max_depth"));
    r.throughputCutoff = render.number("throughput_cutoff");
    r.specularSplits = int(render.integer("specular_splits"));
    r.seed = render.unsignedInteger("seed");
    r.tileSize = int(render.integer("tile_size"));
    const std::string order = render.choice("tile_order");
    r.tileOrder = order == "spiral"  ? TileOrder::Spiral
                  : order == "morton"  ? TileOrder::Morton
                  : order == "hilbert" ? TileOrder::Hilbert
                  : order == "cost"    ? TileOrder::CostFirst
                                       : TileOrder::Scanline;
    const std::string partitioner = render.choice("partitioner");
    r.partitioner = partitioner == "auto"     ? Partitioner::Auto
                    : partitioner == "static" ? Partitioner::Static
                    : partitioner == "queue"  ? Partitioner::Queue
                                              : Partitioner::Simple;
    r.lightSampling = render.choice("light_sampling") == "area" ? LightSampling::Area : LightSampling::SolidAngle;
    r.shadow.ratioEstimator = render.choice("estimator") == "ratio";
    r.cameraSampling = render.choice("camera_sampling") == "sobol" ? CameraSampling::Sobol : CameraSampling::Stratified;
    if (const auto v = render.value("adaptive")) parseAdaptive(*v, r.adaptive);
    const std::string storage = render.choice("shape_storage");
    r.shapeStorage = storage == "compact" ? ShapeStorage::Compact : storage == "expanded" ? ShapeStorage::Expanded : ShapeStorage::Auto;
    if (const auto v = render.value("shadow_samples")) parseShadowSamples(*v, r.shadow);
    if (const auto v = render.value("spp_split")) {
        long long part = 0, parts = 0;
        if (!v->isArray() || v->size() != 2 || !v->at(0).integer(part) || !v->at(1).integer(parts))
            v->fail("expected [k, K], two whole numbers, got " + v->brief());
        // K <= spp <= n keeps every part non-empty without knowing the stratum grid here.
        if (!(0 <= part && part < parts && parts <= r.spp))
            v->fail("expected [k, K] with 0 <= k < K <= spp (" + std::to_string(r.spp) + ")");
        // A pixel's adaptive rounds depend on every sample before them: a part cannot start midway.
        if (r.adaptive.enabled) v->fail("spp_split cannot be combined with render.adaptive");
        r.splitPart = int(part);
        r.splitParts = int(parts);
    }
    parseTargetError(render, r);
}

}  // namespace penumbra
