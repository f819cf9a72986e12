// renderToTarget: render.target_error — renders until the image's relMSE (mean over pixels and
// R, G, B of (x − r)²/(r² + 0.01) against the converged image r, tools/convergence.py's metric)
// is estimated at or below settings.targetError, choosing the spp on its own.
//  - Every pixel's samples alternate between two decorrelated halves (integrator/sample_halves.h);
//    the halves' difference estimates the image's variance with no reference, and since the
//    estimator is unbiased the variance is its expected relMSE.
//  - A pilot round of kPilotSpp samples per pixel, then rounds to the spp that the last estimate
//    predicts for the target along relMSE ∝ spp^−α (α from the last two rounds, or kPilotRate
//    after the pilot), until the estimate is at or below the target or settings.spp (the most
//    samples) is reached. Each round adds to the same film: every sample taken is in the image,
//    so the work is that of rendering the final spp directly plus one pass over the tiles per
//    round.
//  - The image is a pure function of the scene and seed, as any render is: the rounds and their
//    sizes follow from estimates that are themselves deterministic.
//  - An interrupt request ends it after the round's tiles running finish (RenderStats::log).
#pragma once

#include "integrator/renderer.h"

namespace penumbra {

RenderStats renderToTarget(const RenderScene& scene, const Accel& accel, const PerspectiveCamera& camera,
                           const RenderSettings& settings, Film& film, const RenderOptions& options = {});

}  // namespace penumbra
