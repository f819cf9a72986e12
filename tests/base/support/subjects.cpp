#include "support/subjects.h"

namespace penumbra::test {

Placement randomPlacement(Rng& rng, double distance) {
    return makePlacement("random", rng.direction(), rng.uniform(0, M_PI), rng.direction() * distance);
}

FrustumSpec randomFrustumSpec(Rng& rng, double distance, double taperLo, double taperHi) {
    FrustumSpec spec;
    spec.r0 = rng.logUniform(1e-3, 10);
    spec.height = spec.r0 * rng.logUniform(1e-3, 1e3);
    spec.r1 = spec.r0 * (taperLo == taperHi ? taperLo : rng.uniform(taperLo, taperHi));
    const double smallest = std::fmin(spec.height, std::fmax(spec.r0, spec.r1));
    const double scale = std::fmax(1.0, 4096 * ulpAt(distance) / smallest);
    spec.r0 *= scale;
    spec.r1 *= scale;
    spec.height *= scale;
    return spec;
}

std::vector<Placement> placementsWithNear() {
    return {placements()[0], makePlacement("near-oblique", {0.37, -0.61, 0.70}, 1.2345, {7.0001, -5.8003, 4.1002}),
            placements()[1]};
}

Placement alignedTo(const Placement& P, const Vec3& origin, const Vec3& end) {
    const Vec3d z = normalize(Vec3d(end) - Vec3d(origin));
    Vec3d x(P.rot[0][0], P.rot[1][0], P.rot[2][0]);
    x = normalize(x - z * dot(x, z));
    const Vec3d y = cross(z, x);
    Placement a = P;
    for (int i = 0; i < 3; ++i) {
        a.rot[i][0] = x[i];
        a.rot[i][1] = y[i];
        a.rot[i][2] = z[i];
    }
    a.shift = Vec3d(origin);
    return a;
}

}  // namespace penumbra::test
