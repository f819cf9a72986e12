#include "textures/bump.h"

#include "textures/texture.h"

namespace penumbra {

Vec3 BumpMap::surfaceGradient(const SurfaceHit& hit) const {
    if (!height_->hasGradient()) return surfaceGradientByDifferences(hit);
    const Vec3 n = hit.ns;
    // ∇(h∘objectFromWorld) = objectFromWorldᵀ·∇h; its component along n does not tilt the normal.
    const Vec3 gradient = hit.objectFromWorld.applyTranspose(height_->gradient(hit.pObject));
    return gradient - n * dot(n, gradient);
}

Vec3 BumpMap::surfaceGradientByDifferences(const SurfaceHit& hit) const {
    const Vec3 n = hit.ns;
    // Tangent frame from dpdu where it has a component off the normal, else any.
    Vec3 s = hit.dpdu - n * dot(n, hit.dpdu);
    const float sLength = length(s);
    Frame frame = Frame::fromNormal(n);
    if (sLength > 1e-12f) frame = {s / sLength, cross(n, s / sLength), n};
    auto derivative = [&](const Vec3& direction) {
        const Vec3 offset = hit.objectFromWorld.apply(direction * kStep);
        return (height_->value(hit.pObject + offset) - height_->value(hit.pObject - offset)) / (2 * kStep);
    };
    return frame.s * derivative(frame.s) + frame.t * derivative(frame.t);
}

void BumpMap::apply(SurfaceHit& hit) const {
    if (amount_ == 0) return;
    Vec3 bumped = hit.ns - surfaceGradient(hit) * amount_;
    float len = length(bumped);
    if (!(len > 0) || !std::isfinite(len)) return;
    bumped = bumped / len;
    // Facing away from the viewer would shade black: tilt back into the visible hemisphere.
    const float cosView = dot(bumped, hit.wo);
    constexpr float kMinCos = 1e-3f;
    if (cosView < kMinCos) {
        bumped = bumped + hit.wo * (kMinCos - cosView);
        bumped = normalize(bumped);
    }
    hit.ns = bumped;
}

}  // namespace penumbra
