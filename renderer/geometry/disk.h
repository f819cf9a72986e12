// Disk: the flat disk of `radius` around `centre`, perpendicular to `normal`. It is two-sided:
// a ray hits it from either side, and n (and ShapeHit.ng) is always the disk's own unit normal,
// whichever side was hit; a disk has no inside, so `inside` is always false. A ray lying in the
// disk's plane never hits it (it has no thickness to hit). World units; t in units of |ray.d|.
//
// Local frame: origin at the centre, frame = FrameT::fromNormal(normal), the disk is z = 0,
// x² + y² <= r². u = φ/2π ∈ [0, 1), φ the azimuth from frame.s toward frame.t; v = 1 − ρ/r
// (1 at the centre, 0 on the rim), so that cross(dpdu, dpdv) points along n.
#pragma once

#include <string>

#include "geometry/bounds.h"
#include "geometry/ray.h"
#include "geometry/shape_frame.h"
#include "geometry/shape_hit.h"

namespace penumbra {

struct Disk {
    static constexpr const char* kKind = "disks";
    ShapeFrame local;  // frame.n is the unit normal
    double radius = 0;

    // Expects validateDisk(centre, normal, radius) to have passed; `normal` need not be unit.
    static Disk make(const Vec3& centre, const Vec3& normal, float radius);
    // The disk as the scene gave it (28 bytes, against the 104 of a Disk).
    struct Compact {
        Vec3 centre, normal;
        float radius;
        Disk expand() const { return make(centre, normal, radius); }
    };

    Bounds3 bounds() const;
    bool intersect(const Ray& ray, ShapeHit& hit) const;
    bool occluded(const Ray& ray) const;
    ShapeSurface surface(const Ray& ray, const ShapeHit& hit) const;
};

std::string validateDisk(const Vec3& centre, const Vec3& normal, float radius);

}  // namespace penumbra
