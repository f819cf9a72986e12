// RenderScene: the flattened, read-only scene the integrator renders, built once by the
// loader from a scene file. World space, scene units. Geometry is grouped by primitive kind
// (geometry/geometry.h: one set per analytic shape type, one per mesh, one for the quads and
// one for the quad lights' faces), so the tracer builds one Embree geometry per set, never one
// per primitive. Prototypes hold geometry in object spaces of their own, placed by the
// scene's instance sets. Materials and lights are referenced by index.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/parallel.h"
#include "geometry/geometry.h"
#include "geometry/instance_set.h"
#include "lights/light.h"
#include "lights/quad_light.h"
#include "materials/material.h"

namespace penumbra {

// Defaults are the measured winners of tools/speed_vs_error.sh (tools/reports/convergence_*.md):
// a fixed 8 rays reached every error target sooner than 4, 16, the seed's adaptive 4…64 and
// the ratio estimator; stratified per pixel, reuse off and 8 after a specular bounce, too
// (tools/reports/shadows.md).
struct ShadowSampling {
    int minSamples = 8;   // per quad light per shading point; even, >= 2
    int maxSamples = 8;   // even, >= minSamples
    float tolerance = 0.05f;
    bool ratioEstimator = false;  // Heitz et al. 2018: exact unshadowed light per lobe × sampled visibility
    // A pixel's camera samples share one stratification of each light: sample s takes points
    // [s·maxSamples/2, …) of its pixel's two streams rather than streams of its own
    // (integrator/renderer.cpp). 31–50 % lower relMSE at 16–64 spp for the same rays on
    // default.json and analytic_wall.json (tools/reports/shadows.md).
    bool pixelStratified = true;
    // What the renderer does with it: shared only at a fixed count. The adaptive rule's
    // per-sample decisions (stream B's pilot decides A's count) would correlate with a shared net:
    // both streams take the same point numbers under different scrambles, so a pixel's extended
    // samples become a fixed function of A's strata, and the unextended samples' pilots (the
    // first points of blocks of maxSamples/2) all fall in the same narrow strips of the light.
    // At a penumbra point that was 13.8× the variance of samples stratified on their own (3.4×
    // with pilots and extra rays from separate sequences; PixelShadows.AdaptiveCountsStratifyPerSample),
    // and a plateau of relMSE ≈ 1.4e-3 on default.json (tools/reports/convergence_default.md, 2026-12-16).
    bool sharesPixelStratification() const { return pixelStratified && minSamples == maxSamples; }
    // Fixed rays per quad light at a hit reached through a specular bounce (even, >= 2); 0: as at
    // the camera's hit (minSamples … maxSamples).
    int specularSamples = 0;
    // Per-pixel visibility reuse (integrator/direct_lighting.h, LightHistory): once reuseAfter traced
    // estimates of a pixel's first hits on one primitive all found a light fully visible or all
    // fully hidden, later ones trace its rays with probability reuseProbability (1: always).
    float reuseProbability = 1;
    int reuseAfter = 2;
};

enum class CameraSampling { Stratified, Sobol };

// Adaptive anti-aliasing: a pixel takes rounds of `spp` camera samples until the standard
// error of its luminance is at most targetError × its mean (and at least 1e-3 absolute), or
// maxSpp samples.
struct AdaptiveSampling {
    bool enabled = false;
    int maxSpp = 256;
    float targetError = 0.02f;
};

// The order tiles start in (integrator/tile_order.h says what each means).
enum class TileOrder { Scanline, Spiral, Morton, Hilbert, CostFirst };

struct RenderSettings {
    int spp = 16;
    int maxDepth = 8;               // specular bounces followed
    float throughputCutoff = 1e-3f; // paths whose weight falls below this are not traced
    int specularSplits = 8;         // two-lobe hits along a path that follow both lobes; then one, by roulette
    uint64_t seed = 0;
    int tileSize = 16;
    TileOrder tileOrder = TileOrder::Scanline;
    Partitioner partitioner = Partitioner::Simple;
    ShadowSampling shadow;
    LightSampling lightSampling = LightSampling::Area;
    CameraSampling cameraSampling = CameraSampling::Sobol;
    AdaptiveSampling adaptive;
    ShapeStorage shapeStorage = ShapeStorage::Auto;
    // spp_split: this render takes part splitPart of splitParts of each pixel's samples.
    int splitPart = 0, splitParts = 1;
    // render.target_error: the relMSE to render to (integrator/target_error.h), 0 for a fixed
    // spp; then spp is render.max_spp, the most camera samples per pixel it may take.
    double targetError = 0;
};

struct RenderScene {
    std::vector<std::unique_ptr<Material>> materials;
    std::vector<std::string> materialNames;
    std::vector<std::unique_ptr<Light>> lights;
    // Light groups (a light's `group`): lightGroup[l] indexes lightGroupNames, in the order the
    // groups first appear; every light is in exactly one, so the groups' beauties sum to the beauty.
    std::vector<uint32_t> lightGroup;
    std::vector<std::string> lightGroupNames;
    // Before `geometries`, which may hold instances of them (so they are destroyed after).
    std::vector<std::unique_ptr<Prototype>> prototypes;
    GeometryList geometries;  // registered with the tracer in this order
    // Every object's name (an object's `name`, a bulk set's rows, each instance's prototype
    // objects), indexed by what Geometry::objectOf returns: the object_id and crypto_object AOVs.
    ObjectNames objects;
};

}  // namespace penumbra
