// The stable quadratic root pair and the parameter spans the analytic shapes combine.
//
// Shapes solve a·t² + 2·bHalf·t + c = 0 (the "half b" form saves two factors of 2). The caller
// supplies the quarter discriminant disc = bHalf² − a·c, computed its own cancellation-free way
// (from a perpendicular distance, Haines et al., Ray Tracing Gems ch. 7), never as that
// difference of two large products. The roots are then q = −(bHalf + sign(bHalf)·√disc),
// t0 = q/a, t1 = c/q, which never subtracts nearly equal numbers (Numerical Recipes §5.6).
#pragma once

#include <cmath>
#include <limits>
#include <utility>

namespace penumbra {

// A closed span [lo, hi] of ray parameters; empty unless lo <= hi (so a NaN end makes it empty).
struct Span {
    double lo, hi;

    static constexpr Span everything() {
        return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    }
    static constexpr Span nothing() {
        return {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    }
    constexpr bool isEmpty() const { return !(lo <= hi); }
};

// Roots t0 <= t1 of a·t² + 2·bHalf·t + c = 0, given disc = bHalf² − a·c >= 0.
// a may be 0 when bHalf is not (the equation is linear): the lone root is then c/q and the
// other one is ±inf, which is what a span bounded by "the other root" needs. a == bHalf == 0
// is the caller's to handle (the equation says nothing about t).
inline void stableRoots(double a, double bHalf, double c, double disc, double& t0, double& t1) {
    const double q = -(bHalf + std::copysign(std::sqrt(disc), bHalf));
    if (q == 0) {
        // bHalf == 0 and disc == 0: a double root at the parabola's vertex, t = 0.
        t0 = t1 = 0;
        return;
    }
    t0 = q / a;
    t1 = c / q;
    if (t0 > t1) std::swap(t0, t1);
}

}  // namespace penumbra
