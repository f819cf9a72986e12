#include "lights/quad_light.h"

#include <cmath>

#include "lights/spherical_rectangle.h"

namespace penumbra {

QuadLight::QuadLight(const Parallelogram& shape, const Color& radiance, LightSampling sampling)
    : shape_(shape), n_(shape.normal()), area_(shape.area()), radiance_(radiance) {
    const double cosEdges = dot(normalize(Vec3d(shape.edgeU)), normalize(Vec3d(shape.edgeV)));
    solidAngle_ = sampling == LightSampling::SolidAngle && std::abs(cosEdges) < 1e-6;
}

// solidAnglePerSample: 1/pdf in solid angle when known (solid-angle sampling), else 0 for
// area sampling, whose 1/pdf is A·cosθl / r².
LightSample QuadLight::toSample(const Vec3& pRef, const Vec3& pLight, float solidAnglePerSample) const {
    const Vec3 d = pLight - pRef;
    // One division per sample, not four: this runs for every shadow ray.
    const float inverseDistance = 1 / std::sqrt(lengthSquared(d));
    const Vec3 wi = d * inverseDistance;
    const float cosLight = -dot(wi, n_);
    if (!(cosLight > 0)) return {pLight, wi, Color(), Color()};  // the back of the light
    const float inversePdf =
        solidAnglePerSample > 0 ? solidAnglePerSample : area_ * cosLight * (inverseDistance * inverseDistance);
    return {pLight, wi, radiance_, radiance_ * inversePdf};
}

void QuadLight::sample(const Vec3& pRef, int count, const float* u, const float* v, LightSample* out) const {
    SphericalRectangle rectangle;
    if (solidAngle_ && rectangle.init(Vec3d(pRef), Vec3d(shape_.corner), Vec3d(shape_.edgeU), Vec3d(shape_.edgeV))) {
        const float omega = float(rectangle.solidAngle());
        for (int i = 0; i < count; ++i) out[i] = toSample(pRef, Vec3(rectangle.sample(u[i], v[i])), omega);
        return;
    }
    for (int i = 0; i < count; ++i) out[i] = toSample(pRef, shape_.point(u[i], v[i]), 0);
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
