// Direct illumination of a shading point from every light (Whitted-style: no indirect
// diffuse). For each light the estimate is Σ f(wo, wi)·|cos θi|·Le/pdf·V over its samples.
// Point lights take one shadow ray. Quad lights take adaptive, stratified shadow rays
// (see estimateAreaLight in the .cpp for the sampling scheme and why it is unbiased).
#pragma once

#include <cstdint>

#include "accel/accel.h"
#include "core/stats.h"
#include "math/color.h"
#include "scene/render_scene.h"

namespace penumbra {

struct DirectLightingResult {
    Color radiance;         // reflected radiance toward wo, W·sr⁻¹·m⁻²
    int shadowRays = 0;     // rays traced for this estimate
};

DirectLightingResult estimateDirectLighting(const RenderScene& scene, const Accel& accel, const SurfaceHit& hit,
                                            const Material& material, const ShadowSampling& sampling,
                                            uint64_t sampleKey);

}  // namespace penumbra
