#include "lights/quad_light.h"

#include <cmath>

#include "lights/spherical_rectangle.h"
#include "math/batch.h"

namespace penumbra {

QuadLight::QuadLight(const Parallelogram& shape, const Color& radiance, LightSampling sampling)
    : shape_(shape), n_(shape.normal()), area_(shape.area()), radiance_(radiance) {
    const double cosEdges = dot(normalize(Vec3d(shape.edgeU)), normalize(Vec3d(shape.edgeV)));
    solidAngle_ = sampling == LightSampling::SolidAngle && std::abs(cosEdges) < 1e-6;
}

namespace {

// What sample i needs of the light, copied out of it so that the stores to the samples (floats
// like the light's own, and the receiving point's) do not make the compiler reload it in every
// lane.
struct Emitter {
    Vec3 n;
    float area;
    Color radiance;
};

// Sample i toward pLight. solidAnglePerSample: 1/pdf in solid angle when known (solid-angle
// sampling), else 0 for area sampling, whose 1/pdf is A·cosθl / r². Every product is computed
// and then selected, never computed under a condition: the compiler may then run a loop over
// lanes as vector instructions (it must not start a floating-point operation the code would
// not have run).
inline void store(int i, const Vec3& pRef, const Vec3& pLight, const Emitter& e, float solidAnglePerSample,
                  LightSamples& out) {
    const Vec3 d = pLight - pRef;
    // One division per sample, not four: this runs for every shadow ray.
    const float inverseDistance = 1 / std::sqrt(lengthSquared(d));
    const Vec3 wi = d * inverseDistance;
    const float cosLight = -dot(wi, e.n);
    const bool front = cosLight > 0;  // else the back of the light: no light
    const float areaInversePdf = e.area * cosLight * (inverseDistance * inverseDistance);
    const float inversePdf = solidAnglePerSample > 0 ? solidAnglePerSample : areaInversePdf;
    const Color weight = e.radiance * inversePdf;
    out.pLight.set(i, pLight);
    out.wi.set(i, wi);
    out.Le.r[i] = front ? e.radiance.r : 0.0f;
    out.Le.g[i] = front ? e.radiance.g : 0.0f;
    out.Le.b[i] = front ? e.radiance.b : 0.0f;
    out.weight.r[i] = front ? weight.r : 0.0f;
    out.weight.g[i] = front ? weight.g : 0.0f;
    out.weight.b[i] = front ? weight.b : 0.0f;
}

// Area sampling's batch: the lanes of one loop, which runs as vector instructions — only with
// the (u, v) arrays __restrict (else the compiler would need a run-time overlap check of each
// of the 12 output arrays against both, more than it makes, and keeps the loop scalar), and as
// AVX2's 8 lanes where the CPU has them (the default batch of 8 samples in one step; no "fma"
// among the targets: each lane's bits are the scalar code's).
PENUMBRA_TARGET_CLONES("avx2", "default") void sampleByArea(const Parallelogram& shapeIn, const Vec3& pRefIn,
                                                            const Emitter& emitterIn, int count,
                                                            const float* __restrict u, const float* __restrict v,
                                                            LightSamples& out) {
    const Parallelogram shape = shapeIn;  // copies, so the stores to the samples need no reloads
    const Vec3 pRef = pRefIn;
    const Emitter emitter = emitterIn;
    for (int i = 0; i < count; ++i) store(i, pRef, shape.point(u[i], v[i]), emitter, 0, out);
}

}  // namespace

void QuadLight::sample(const Vec3& pRefIn, int count, const float* u, const float* v, LightSamples& out) const {
    const Emitter emitter{n_, area_, radiance_};
    const Vec3 pRef = pRefIn;  // a copy, as the light's members are
    SphericalRectangle rectangle;
    if (solidAngle_ && rectangle.init(Vec3d(pRef), Vec3d(shape_.corner), Vec3d(shape_.edgeU), Vec3d(shape_.edgeV))) {
        const float omega = float(rectangle.solidAngle());
        for (int i = 0; i < count; ++i) store(i, pRef, Vec3(rectangle.sample(u[i], v[i])), emitter, omega, out);
        return;
    }
    sampleByArea(shape_, pRef, emitter, count, u, v, out);
}

bool QuadLight::emittingPolygon(const Vec3& p, EmitterPolygon& out) const {
    out.radiance = radiance_;
    out.count = 0;
    // One-sided: a point behind the emitting side receives nothing.
    if (!(dot(p - shape_.corner, n_) > 0)) return true;
    for (int i = 0; i < 4; ++i) out.vertices[i] = Vec3d(shape_.vertex(i));
    out.count = 4;
    return true;
}

}  // namespace penumbra
