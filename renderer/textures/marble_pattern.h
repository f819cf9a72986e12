// MarblePattern: the origin text's marble — concentric shells about the texture-space origin,
// bent by noise. Two noise values, one at p and one at the offset point p + o,
//   r = fbm(p),  r₂ = fbm(p + o),
//   x′ = x + T·cycloidal(x + r),   y′ = y + T·cycloidal(y + r₂),   z′ = z,
//   value(p) = triangleWave(|p′|) ∈ [0,1]
// with cycloidal(x) = sin 2πx and triangleWave(s) = 2·min(fract s, 1 − fract s) (waves.h):
// 0 on the spheres |p′| = k, 1 on |p′| = k + ½, one band per texture-space unit of radius.
// With T = 0 the noise drops out: value(p) = triangleWave(|p|).
// gradient(p) is analytic almost everywhere (chain rule through the two fbm gradients):
//   ∇x′ = e_x + T·cycloidal′(x + r)·(e_x + ∇r),  ∇y′ = e_y + T·cycloidal′(y + r₂)·(e_y + ∇r₂),
//   ∇value = triangleWave′(|p′|) · (x′∇x′ + y′∇y′ + z′e_z) / |p′|      (0 where p′ = 0)
// where triangleWave′ = ±2 takes its one-sided value at the band crests and troughs.
//
// Parameters (MarbleParams):
//   seed           uint64         0        selects the noise
//   interpolation  Interpolation  Quintic  Quintic = gradient noise, Cosine = the text's value noise
//   fbm            FbmParams      fbm.h    the "Noise" of the text: octaves 4, persistence 0.5, ...
//   turbulence     float          0.25     T ≥ 0, the text's Turbulenz: how far the shells bend,
//                                          in texture units (0 = perfect shells; 0.25 keeps them
//                                          recognisable, 0.5 and more breaks them into veins)
//   offset         Vec3  (1000.3183, 17.1828, 31.4159)
//                                          o, the text's "arbitrarily large shift" (it used 1000
//                                          in x). Not whole numbers and not only along x: the
//                                          noise is periodic (256) and octave i samples at
//                                          f·2ⁱ·o, so with o = (1000, 0, 0) = 125·8·e_x every
//                                          octave i ≥ 5 of r₂ would equal that of r. With this o
//                                          every octave's shift stays ≥ 2 cells (mostly ≥ 5) from
//                                          a whole period in some axis, for every frequency
//                                          0.1..10 (checked in steps of 0.001), so r₂'s lattice
//                                          corners are never r's. r₂ is evaluated with
//                                          Fbm::shifted, so a large o costs no precision.
#pragma once

#include <cstdint>
#include <string>

#include "math/vec3.h"
#include "textures/fbm.h"
#include "textures/noise.h"
#include "textures/pattern.h"

namespace penumbra {

struct MarbleParams {
    uint64_t seed = 0;
    Interpolation interpolation = Interpolation::Quintic;
    FbmParams fbm;
    float turbulence = 0.25f;
    Vec3 offset = Vec3(1000.3183f, 17.1828f, 31.4159f);
};

// "" when valid, else what is wrong and what is allowed.
std::string validateMarble(const MarbleParams& params);

class MarblePattern : public Pattern {
  public:
    // Throws Error with validateMarble's message when the parameters are invalid.
    explicit MarblePattern(const MarbleParams& params);

    float value(const Vec3& p) const override;
    bool hasGradient() const override { return true; }
    Vec3 gradient(const Vec3& p) const override;
    const MarbleParams& params() const { return params_; }

  private:
    MarbleParams params_;
    Fbm fbm_;          // r
    Fbm fbmAtOffset_;  // r₂: the same fbm at p + o
};

}  // namespace penumbra
