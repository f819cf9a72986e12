// SampleHalves: a render taken in rounds whose camera samples alternate between two decorrelated
// halves of each pixel's samples (sample s is sample ⌊s/2⌋ of half s mod 2, each half keyed on its
// own: integrator/renderer.cpp), so that the two halves' means a and b are independent estimates
// of the pixel and E[(a − b)²]/4 is the variance of the image's pixel, (a + b)/2 — an error
// estimate without a reference (integrator/target_error.h). A round takes samples [begin, end) of
// every pixel and adds them to the film's earlier ones; begin and end are even, so each half holds
// end/2 samples after it.
#pragma once

#include <vector>

#include "image/film.h"
#include "math/color.h"

namespace penumbra {

struct SampleHalves {
    int begin = 0, end = 0;
    // Per data-window pixel (row-major from its top-left), the radiance sums of half 0 and half 1
    // (2 colours), in W·sr⁻¹·m⁻² × samples.
    std::vector<Color> sums;

    // relMSE of the image, mean over pixels and R, G, B of Var/(mean² + 0.01) (the reports'
    // metric with the image's own mean for the converged value), estimated by (a − b)²/4.
    double estimatedRelMse() const;
};

// A pixel of `earlierSpp` samples (`earlier`, as the film holds it: AOVs it lacks read as 0)
// continued by `round` (round.spp more): its beauty is the halves' sums over all samples, every
// AOV the sample-weighted mean of the two (depth the nearer, spp and cost the sums, the error
// that of the mean of both).
FilmPixel continuePixel(const FilmPixel& earlier, int earlierSpp, const FilmPixel& round, const Color* halfSums);

}  // namespace penumbra
