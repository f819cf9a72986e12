// Vec3Batch and ColorBatch: kSampleBatch vectors or colours stored one array per component
// (structure of arrays), the layout of Embree's ray packets. A loop over a batch's lanes that
// does one lane's scalar arithmetic compiles to vector instructions (SSE2: 4 lanes at once; the
// hot loops also as AVX2 clones, 8 lanes, picked for the CPU at load time by target_clones),
// each lane's result bit for bit the scalar one: the same operations in the same order, and
// neither the build nor any clone's target enables FMA contraction or reassociation.
#pragma once

#include "math/color.h"
#include "math/vec3.h"

// PENUMBRA_TARGET_CLONES("avx2", "default"): the function compiled for each target, the version
// for the CPU picked when the program is loaded (GCC's target_clones, an ifunc); for loops over a
// batch's lanes. Never "fma" among the targets: contraction would change bits. Empty where the
// clones cannot be had: under ThreadSanitizer, whose instrumented ifunc resolvers (GCC 12) run
// before its runtime is set up and crash the program as it starts, and under Clang (14), which
// cannot clone function templates; those builds (thread checks, fuzzing) run the default code;
// and with -DPENUMBRA_NO_TARGET_CLONES, to check that the default code gives the clones' bits.
#if defined(__clang__) || defined(__SANITIZE_THREAD__) || defined(PENUMBRA_NO_TARGET_CLONES)
#define PENUMBRA_TARGET_CLONES(...)
#else
#define PENUMBRA_TARGET_CLONES(...) [[gnu::target_clones(__VA_ARGS__)]]
#endif

namespace penumbra {

// The lanes of the renderer's batches: a shading point's light samples toward one light, up to
// two 16-wide Embree packets of shadow rays.
inline constexpr int kSampleBatch = 32;

struct Vec3Batch {
    alignas(16) float x[kSampleBatch], y[kSampleBatch], z[kSampleBatch];

    Vec3 operator[](int i) const { return {x[i], y[i], z[i]}; }
    void set(int i, const Vec3& v) {
        x[i] = v.x;
        y[i] = v.y;
        z[i] = v.z;
    }
};

struct ColorBatch {
    alignas(16) float r[kSampleBatch], g[kSampleBatch], b[kSampleBatch];

    Color operator[](int i) const { return {r[i], g[i], b[i]}; }
    void set(int i, const Color& c) {
        r[i] = c.r;
        g[i] = c.g;
        b[i] = c.b;
    }
    bool isBlack(int i) const { return r[i] == 0 && g[i] == 0 && b[i] == 0; }
};

}  // namespace penumbra
