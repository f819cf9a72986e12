// RayCounts: rays traced, by kind, and the camera samples dropped for a radiance that was not
// finite. Each tile task counts into its own local instance and adds it to the render's total
// once per tile, so counting is never shared in the hot path.
#pragma once

#include <cstdint>

namespace penumbra {

struct RayCounts {
    uint64_t camera = 0;
    uint64_t shadow = 0;
    uint64_t reflection = 0;
    uint64_t refraction = 0;
    uint64_t nonFiniteSamples = 0;  // camera samples whose radiance was NaN or infinite: counted as black

    uint64_t total() const { return camera + shadow + reflection + refraction; }
    RayCounts& operator+=(const RayCounts& o) {
        camera += o.camera;
        shadow += o.shadow;
        reflection += o.reflection;
        refraction += o.refraction;
        nonFiniteSamples += o.nonFiniteSamples;
        return *this;
    }
};

}  // namespace penumbra
