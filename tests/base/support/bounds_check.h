// HARD_CASES #27: a shape's box must contain its surface and be tight. Surface points are
// sampled in long double from the shape's float inputs (not from the code under test), and the
// box is compared with the analytic one, per face: excess = how far the face lies outside the
// analytic face. "Tight" means excess <= 1% of the box's largest extent plus the float spacing
// (3 ulps) at the face: a box 1e5 from the origin cannot be tighter than its coordinates' ulp.
#pragma once

#include "geometry/bounds.h"
#include "support/shape_check.h"

namespace penumbra::test {

using V3L = Vec3T<long double>;

struct BoxStats {
    long samples = 0, outside = 0, loose = 0;
    double maxExcessFraction = 0;  // of the largest extent, for boxes resolved to 0.1% of it
    double maxExcessUlps = 0;      // of max(|face coordinate|, extent)
};

// Surface of the frustum base→top with radii r0, r1 (caps included), the sphere, the disk.
void checkFrustumBox(const Bounds3& box, const Vec3& base, const Vec3& top, float r0, float r1, Rng& rng, int samples,
                     BoxStats& stats);
void checkSphereBox(const Bounds3& box, const Vec3& centre, float r, Rng& rng, int samples, BoxStats& stats);
void checkDiskBox(const Bounds3& box, const Vec3& centre, const Vec3& normal, float r, Rng& rng, int samples,
                  BoxStats& stats);

}  // namespace penumbra::test
