// WorkCounters: what the tracer did, counted where it happens (Embree's user-geometry callbacks,
// the closest hits, each shading point's shadow rays) on the thread doing it. Every thread counts
// into its own thread_local instance — no atomics, no locks, nothing shared — and the tile
// scheduler takes the difference around each tile and adds it to that tile's worker's totals,
// which sit on cache lines of their own (integrator/tile_scheduler.h). A build configured with
// -DPENUMBRA_WORK_COUNTERS=OFF compiles the counting out, to measure what it costs
// (tools/profiling_bench.sh).
#pragma once

#include <cstdint>

#ifndef PENUMBRA_WORK_COUNTERS
#define PENUMBRA_WORK_COUNTERS 1
#endif

namespace penumbra {

struct WorkCounters {
    // Geometry kinds in the slots Accel gives them (Accel::kinds); kinds past the last
    // slot share it.
    static constexpr int kKinds = 16;
    // Shadow rays per shading point: bin 0 holds 0 rays, bin b ≥ 1 holds 2^(b-1) … 2^b − 1,
    // the last bin everything above.
    static constexpr int kShadowBins = 18;

    uint64_t primitiveTests[kKinds] = {};  // analytic primitives tested by the user-geometry callbacks (one per ray lane)
    uint64_t hits[kKinds] = {};            // closest hits turned into shading records
    uint64_t shadowRaysPerPoint[kShadowBins] = {};

    // The count's bit width, capped at the last bin: one instruction (bsr) where a loop over the
    // bits took ~18 per shading point.
    static int shadowBin(int rays) {
        if (rays <= 0) return 0;
        const int width = 32 - __builtin_clz(unsigned(rays));
        return width < kShadowBins - 1 ? width : kShadowBins - 1;
    }
    WorkCounters& operator+=(const WorkCounters& o) { return combine(o, 1); }
    WorkCounters& operator-=(const WorkCounters& o) { return combine(o, ~uint64_t(0)); }  // wraps: differences of counts that only grow

  private:
    WorkCounters& combine(const WorkCounters& o, uint64_t sign) {
        for (int i = 0; i < kKinds; ++i) {
            primitiveTests[i] += sign * o.primitiveTests[i];
            hits[i] += sign * o.hits[i];
        }
        for (int i = 0; i < kShadowBins; ++i) shadowRaysPerPoint[i] += sign * o.shadowRaysPerPoint[i];
        return *this;
    }
};

// This thread's counters (inline, so every access is a plain thread-local address, no call).
inline thread_local WorkCounters tWorkCounters;

inline void countPrimitiveTests(int kind, uint64_t n) {
    if constexpr (PENUMBRA_WORK_COUNTERS) tWorkCounters.primitiveTests[kind] += n;
}
inline void countHit(int kind) {
    if constexpr (PENUMBRA_WORK_COUNTERS) ++tWorkCounters.hits[kind];
}
inline void countShadingPoint(int shadowRays) {
    if constexpr (PENUMBRA_WORK_COUNTERS) ++tWorkCounters.shadowRaysPerPoint[WorkCounters::shadowBin(shadowRays)];
}

}  // namespace penumbra
