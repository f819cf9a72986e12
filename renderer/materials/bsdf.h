// Bsdf: how a surface scatters light at one hit, as a material resolved it (textures evaluated
// once per hit, not once per light sample): up to kMaxLobes non-delta lobes (materials/lobe.h:
// diffuse, glossy, …) that direct lighting evaluates against light samples, and up to
// kMaxDeltaLobes delta lobes (perfect mirror reflection, refraction), each one direction and a
// weight (reflectance or transmittance per channel) that the Whitted integrator follows with a
// reflection or refraction ray. A Bsdf without lobes takes no shadow rays; one without delta
// lobes starts no reflection or refraction ray.
// The lobes live in the Bsdf's own storage, so building one per hit never allocates; a Bsdf is
// made on the stack, filled by Material::bsdf and read while shading that hit.
#pragma once

#include <new>
#include <type_traits>
#include <utility>

#include "core/check.h"
#include "materials/lobe.h"

namespace penumbra {

struct DeltaLobe {
    Vec3 wi;
    Color weight;
    bool transmission = false;
};

class Bsdf {
  public:
    static constexpr int kMaxLobes = 4;
    static constexpr int kMaxDeltaLobes = 2;
    static constexpr size_t kLobeBytes = 80;

    Bsdf() = default;
    Bsdf(const Bsdf&) = delete;
    Bsdf& operator=(const Bsdf&) = delete;

    template <typename L, typename... Args>
    void add(Args&&... args) {
        static_assert(std::is_base_of_v<Lobe, L> && std::is_trivially_destructible_v<L>);
        static_assert(sizeof(L) <= kLobeBytes && alignof(L) <= kLobeAlignment);
        CHECK_LT(lobeCount_, kMaxLobes);
        lobes_[lobeCount_] = new (storage_[lobeCount_]) L(std::forward<Args>(args)...);
        ++lobeCount_;
    }
    void addDelta(const DeltaLobe& lobe) {
        CHECK_LT(deltaCount_, kMaxDeltaLobes);
        deltas_[deltaCount_++] = lobe;
    }

    int lobeCount() const { return lobeCount_; }
    const Lobe& lobe(int i) const { return *lobes_[i]; }
    int deltaCount() const { return deltaCount_; }
    const DeltaLobe& delta(int i) const { return deltas_[i]; }

    // Σ of every lobe's f(wo, wi), sr⁻¹.
    Color f(const Vec3& wo, const Vec3& wi) const {
        Color sum;
        for (int i = 0; i < lobeCount_; ++i) sum += lobes_[i]->f(wo, wi);
        return sum;
    }

  private:
    static constexpr size_t kLobeAlignment = 16;
    alignas(kLobeAlignment) unsigned char storage_[kMaxLobes][kLobeBytes];
    const Lobe* lobes_[kMaxLobes];
    int lobeCount_ = 0;
    DeltaLobe deltas_[kMaxDeltaLobes];
    int deltaCount_ = 0;
};

}  // namespace penumbra
