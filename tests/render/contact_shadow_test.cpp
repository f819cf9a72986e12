// Contact shadows wherever the scene is placed: objects at gaps of 2⁰ … 2⁻¹³ units above a floor
// (flat plates, disks, upright cones standing on their base cap, thin rods, spheres) under a point
// light, placed at the origin, moved by exact offsets of 2¹⁰ … 2²⁰ on each axis, moved 1e5 along an
// oblique axis, tilted, on a floor 4096 units wide, and as a prototype moved by one instance by
// exact offsets of 2¹⁰, 2¹⁵, 2²⁰ (spawned rays filtered inside the prototype). Every floor point sampled in an object's
// umbra must be in shadow, and every point of a window between the objects lit, for each gap that
// the placement represents: the gap's coordinates are exact in float there (or, where the placement
// rounds, the gap is at least 8 ulps of them) and at least 4 ulps of them — a secondary ray cannot
// start closer to its surface than the rounding of the point it starts at. The floor is one quad
// (Embree's quads) or 4096 triangles of a mesh whose shared edges run through the windows. Floor
// points are found as a renderer finds them: a ray from below meets the floor, Accel::surfaceHit
// builds the hit, the shadow ray is hit.spawnRay toward the light, as direct lighting makes it.
// Under each object, rays spawned between it and the floor (up from the floor, down from the
// object: the analytic shapes' own offsets) must meet the other surface.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "accel/accel.h"
#include "geometry/triangle_mesh.h"
#include "support/render_text.h"

namespace penumbra {
namespace {

enum class Kind { Plate, Disk, Cone, Rod, Sphere };
const char* name(Kind k) {
    static const char* names[] = {"plate", "disk", "cone", "rod", "sphere"};
    return names[int(k)];
}

constexpr int kGaps = 14;  // gaps 2^0 … 2^-13
constexpr double kRodRadius = 1.0 / 16;
const Vec3d kLight(0.25, 40, -0.5);  // in the scene's own frame: the floor is y = 0

// Where a scene in its own frame (floor y = 0, objects above) is put in the world: rotated by
// `degrees` about `axis`, then moved by `offset`; every world coordinate is then rounded to float.
struct ScenePlacement {
    std::string name;
    Vec3d offset;
    Vec3d axis{0, 1, 0};
    double degrees = 0;
    double floorHalfSize = 16;
    bool exact = true;  // a pure translation by a power of two: coordinates exact where representable
    // Floor and objects in a prototype at the origin, moved by one instance (its matrix (1 | offset))
    // rather than written moved; the quad floor only.
    bool instanced = false;

    Vec3d vector(const Vec3d& v) const {
        // Rodrigues' rotation, in double.
        const Vec3d k = axis / length(axis);
        const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
        return v * c + cross(k, v) * s + k * (dot(k, v) * (1 - c));
    }
    Vec3d point(const Vec3d& p) const { return vector(p) + offset; }
    // The world point as the scene stores it.
    Vec3 world(const Vec3d& p) const { return Vec3(point(p)); }
    // Whether p survives the placement exactly (then so does any exact difference of such points).
    bool representable(const Vec3d& p) const {
        if (!exact) return false;
        const Vec3d w = point(p);
        return double(float(w.x)) == w.x && double(float(w.y)) == w.y && double(float(w.z)) == w.z;
    }
    // One ulp of the largest world coordinate near the scene's own point p.
    double ulp(const Vec3d& p) const {
        const Vec3d w = point(p);
        const double m = std::max({std::abs(w.x), std::abs(w.y), std::abs(w.z)});
        return double(nextFloatUp(float(m))) - double(float(m));
    }
};

struct Occluder {
    Kind kind;
    int gapIndex;
    Vec3d foot;  // the point of the floor under the object's lowest point (scene frame)

    double gap() const { return std::ldexp(1.0, -gapIndex); }
    // The object's lowest point, the point it shadows around, and the umbra window's half sizes
    // (x, z) about the shadow of that point.
    Vec3d lowest() const { return foot + Vec3d(0, gap(), 0); }
    Vec3d shadowCentre() const {
        const Vec3d c = kind == Kind::Rod ? lowest() + Vec3d(0, kRodRadius, 0) : lowest();
        return kLight + (c - kLight) * (kLight.y / (kLight.y - c.y));
    }
    Vec3d window() const {
        switch (kind) {
            case Kind::Rod: return {0.375, 0, 0};  // the shadow of the axis (4 ulps wide at 2^18)
            case Kind::Sphere: return {0.125, 0, 0.125};
            default: return {0.375, 0, 0.375};
        }
    }
    // Whether the window is the disc inscribed in that rectangle (round objects) rather than all of it.
    bool roundWindow() const { return kind == Kind::Disk || kind == Kind::Cone || kind == Kind::Sphere; }
    // The points that define the object (so that its placement is exact when they all are).
    std::vector<Vec3d> points() const {
        const Vec3d p = lowest();
        switch (kind) {
            case Kind::Rod: return {p + Vec3d(-0.5, kRodRadius, 0), p + Vec3d(0.5, kRodRadius, 0)};
            case Kind::Sphere: return {p + Vec3d(0, 0.5, 0)};
            case Kind::Cone: return {p, p + Vec3d(0, 1, 0)};
            case Kind::Plate: return {p + Vec3d(-0.5, 0, -0.5)};
            default: return {p};
        }
    }
};

std::vector<Occluder> occluders() {
    std::vector<Occluder> all;
    for (int g = 0; g < kGaps; ++g)
        for (int k = 0; k < 5; ++k)
            all.push_back({Kind(k), g, Vec3d(-13 + 2 * g, 0, -8 + 4 * k)});
    return all;
}

std::string vec(const Vec3& v) {
    char text[96];
    std::snprintf(text, sizeof text, "[%.9g, %.9g, %.9g]", double(v.x), double(v.y), double(v.z));
    return text;
}

// The floor (a quad, if quadFloor) and the objects, as JSON objects separated by commas.
std::string objectsText(const ScenePlacement& at, bool quadFloor) {
    const Vec3d up = at.vector({0, 1, 0});
    std::ostringstream s;
    const double h = at.floorHalfSize;
    if (quadFloor)
        s << R"({"type": "quad", "corner": )" << vec(at.world({-h, 0, -h})) << R"(, "edge_u": )"
          << vec(Vec3(at.vector({0, 0, 2 * h}))) << R"(, "edge_v": )" << vec(Vec3(at.vector({2 * h, 0, 0}))) << "},";
    for (const Occluder& o : occluders()) {
        const Vec3d p = o.lowest();
        switch (o.kind) {
            case Kind::Plate:
                s << R"({"type": "quad", "corner": )" << vec(at.world(p + Vec3d(-0.5, 0, -0.5))) << R"(, "edge_u": )"
                  << vec(Vec3(at.vector({0, 0, 1}))) << R"(, "edge_v": )" << vec(Vec3(at.vector({1, 0, 0}))) << "}";
                break;
            case Kind::Disk:
                s << R"({"type": "disk", "center": )" << vec(at.world(p)) << R"(, "normal": )" << vec(Vec3(up))
                  << R"(, "radius": 0.5})";
                break;
            case Kind::Cone:
                s << R"({"type": "cone", "base": )" << vec(at.world(p)) << R"(, "top": )"
                  << vec(at.world(p + Vec3d(0, 1, 0))) << R"(, "base_radius": 0.5, "top_radius": 0})";
                break;
            case Kind::Rod:
                s << R"({"type": "cylinder", "base": )" << vec(at.world(p + Vec3d(-0.5, kRodRadius, 0))) << R"(, "top": )"
                  << vec(at.world(p + Vec3d(0.5, kRodRadius, 0))) << R"(, "radius": )" << kRodRadius << "}";
                break;
            case Kind::Sphere:
                s << R"({"type": "sphere", "center": )" << vec(at.world(p + Vec3d(0, 0.5, 0))) << R"(, "radius": 0.5})";
                break;
        }
        s << ",";
    }
    std::string text = s.str();
    text.pop_back();  // the last comma
    return text;
}

std::string sceneText(const ScenePlacement& at, bool quadFloor) {
    std::ostringstream s;
    s << R"({"lights": [{"type": "point", "position": )" << vec(at.world(kLight)) << R"(, "intensity": 1}], )";
    if (!at.instanced) {
        s << R"("objects": [)" << objectsText(at, quadFloor) << "]}";
        return s.str();
    }
    const Vec3 t(at.offset);
    char matrix[160];
    std::snprintf(matrix, sizeof matrix, "[1, 0, 0, %.9g, 0, 1, 0, %.9g, 0, 0, 1, %.9g]", double(t.x), double(t.y),
                  double(t.z));
    s << R"("prototypes": {"contact": {"objects": [)" << objectsText(ScenePlacement{"origin", {0, 0, 0}}, quadFloor)
      << R"(]}}, "objects": [{"type": "instance", "prototype": "contact", "matrix": )" << matrix << "}]}";
    return s.str();
}

// The floor as a mesh: 2·64·64 triangles over the same square, vertices shared.
std::unique_ptr<TriangleMesh> floorMesh(const ScenePlacement& at) {
    auto mesh = std::make_unique<TriangleMesh>();
    const int n = 64;
    const double h = at.floorHalfSize;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) mesh->positions.owned().push_back(at.world({-h + 2 * h * i / n, 0, -h + 2 * h * j / n}));
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const uint32_t a = uint32_t(i * (n + 1) + j), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
            for (uint32_t v : {a, b, d, a, d, c}) mesh->indices.push_back(v);
        }
    return mesh;
}

// The floor: a geometry set, and its only primitive there or none (the mesh: all of it); when
// instanced, the set's index in its prototype.
struct Floor {
    const Geometry* geometry;
    uint32_t prim;
    uint32_t inPrototype = PrimitiveRef::kNone;

    bool is(const Accel& accel, const HitRecord& record) const {
        if (inPrototype != PrimitiveRef::kNone) {
            if (record.instID == PrimitiveRef::kNone || record.geomID != inPrototype) return false;
        } else if (record.instID != PrimitiveRef::kNone || &accel.geometry(record.geomID) != geometry) {
            return false;
        }
        return prim == PrimitiveRef::kNone || record.primID == prim;
    }
};

// The contact both ways at the floor point under an object's lowest point: a ray spawned up from
// the floor meets the object, and one spawned down from there meets the floor again, as light
// bouncing between them does — neither offset may skip the other surface.
bool contactSeenBothWays(const Accel& accel, const ScenePlacement& at, const Floor& floor, const Occluder& o) {
    const Vec3 up(at.vector({0, 1, 0}));
    Ray below;
    below.o = at.world(o.foot - Vec3d(0, 1, 0));
    below.d = up;
    below.tMax = 2;
    HitRecord record;
    if (!accel.intersect(below, record) || !floor.is(accel, record)) return false;
    const Ray fromFloor = accel.surfaceHit(below, record).spawnRay(up);
    if (!accel.intersect(fromFloor, record) || floor.is(accel, record)) return false;
    const Ray fromObject = accel.surfaceHit(fromFloor, record).spawnRay(-up);
    return accel.intersect(fromObject, record) && floor.is(accel, record);
}

// Whether the floor point (x, z) of the scene frame is in shadow: -1 when the ray from below
// does not meet the floor there.
int shadowed(const Accel& accel, const ScenePlacement& at, const Vec3& light, const Floor& floor, double x, double z) {
    Ray up;
    up.o = at.world({x, -1, z});
    up.d = Vec3(at.vector({0, 1, 0}));
    up.tMax = 2;
    HitRecord record;
    if (!accel.intersect(up, record) || !floor.is(accel, record)) return -1;
    const SurfaceHit hit = accel.surfaceHit(up, record);
    Ray shadow = hit.spawnRay(light - hit.p);
    shadow.d = light - shadow.o;
    shadow.tMax = 1;
    return accel.occluded(shadow) ? 1 : 0;
}

// Whether `at` represents the gap of `o`: its points exact, or the gap at least 8 ulps of them
// where the placement rounds; and the gap at least 4 ulps of them.
bool represents(const ScenePlacement& at, const Occluder& o) {
    const double ulp = at.ulp(o.lowest());
    bool exact = at.representable(o.foot);
    for (const Vec3d& p : o.points()) exact = exact && at.representable(p);
    return o.gap() >= (exact ? 4 : 8) * ulp;
}

struct Tally {
    int umbraSamples = 0, umbraLit = 0, litSamples = 0, litShadowed = 0, misses = 0, gapsTested = 0, contactsLost = 0;
};

Tally run(const ScenePlacement& at, bool quadFloor) {
    LoadedScene s = loadSceneFromText(sceneText(at, quadFloor), "contact.json", ".");
    Floor floor{nullptr, PrimitiveRef::kNone};
    if (at.instanced) {
        const GeometryList& inPrototype = s.scene.prototypes.at(0)->geometries;
        for (size_t i = 0; i < inPrototype.size(); ++i)
            if (std::string(inPrototype[i]->kind()) == "quads") floor = {inPrototype[i].get(), 0, uint32_t(i)};
    } else if (quadFloor) {
        for (const auto& g : s.scene.geometries)
            if (std::string(g->kind()) == "quads") floor = {g.get(), 0};  // the scene's first quad
    } else {
        s.scene.geometries.push_back(floorMesh(at));
        floor.geometry = s.scene.geometries.back().get();
    }
    EXPECT_NE(floor.geometry, nullptr);
    const Accel accel(s.scene.geometries);
    const Vec3 light = at.world(kLight);
    Tally tally;
    // Sample points on a grid of step 1/16 (so on the mesh's edges, every 1/2 unit, too).
    const double step = 1.0 / 16;
    for (const Occluder& o : occluders()) {
        if (!represents(at, o)) continue;
        ++tally.gapsTested;
        const bool contact = contactSeenBothWays(accel, at, floor, o);
        tally.contactsLost += !contact;
        EXPECT_TRUE(contact) << at.name << (quadFloor ? ", quad floor: " : ", mesh floor: ") << name(o.kind) << " 2^-"
                             << o.gapIndex << " above the floor: a ray between them skipped the other surface";
        // The window's centre on the sampling grid, so some points lie on the mesh's edges; the
        // rod's across its shadow, 4 ulps wide at 2^18, stays where it is.
        const Vec3d w = o.window(), exact = o.shadowCentre();
        const Vec3d c(std::nearbyint(exact.x * 16) / 16, 0, o.kind == Kind::Rod ? exact.z : std::nearbyint(exact.z * 16) / 16);
        int lit = 0, samples = 0;
        for (double dx = -w.x; dx <= w.x; dx += step)
            for (double dz = -w.z; dz <= w.z; dz += step) {
                if (o.roundWindow() && dx * dx + dz * dz > w.x * w.x) continue;
                const int v = shadowed(accel, at, light, floor, c.x + dx, c.z + dz);
                if (v < 0) {
                    ++tally.misses;
                    continue;
                }
                ++samples;
                lit += v == 0;
            }
        tally.umbraSamples += samples;
        tally.umbraLit += lit;
        EXPECT_EQ(lit, 0) << at.name << (quadFloor ? ", quad floor: " : ", mesh floor: ") << name(o.kind) << " 2^-"
                          << o.gapIndex << " above the floor: " << lit << " of " << samples << " umbra points lit";
        // Lit points: a window beside the object, half a unit toward -z.
        int shadowedLit = 0;
        for (double dx = -0.375; dx <= 0.375; dx += 2 * step) {
            const int v = shadowed(accel, at, light, floor, o.foot.x + dx, o.foot.z - 1.25);
            if (v < 0) continue;
            ++tally.litSamples;
            shadowedLit += v;
        }
        tally.litShadowed += shadowedLit;
        EXPECT_EQ(shadowedLit, 0) << at.name << ": lit points beside the " << name(o.kind) << " 2^-" << o.gapIndex
                                  << " in shadow";
    }
    EXPECT_EQ(tally.misses, 0) << at.name << ": rays from below that missed the floor";
    return tally;
}

std::vector<ScenePlacement> placements() {
    std::vector<ScenePlacement> all;
    all.push_back({"origin", {0, 0, 0}});
    for (int e = 10; e <= 20; e += 2) {
        const double o = std::ldexp(1.0, e);
        all.push_back({"offset 2^" + std::to_string(e), {o, o, o}});
    }
    const double far = 1e5 / std::sqrt(3.0);
    ScenePlacement oblique{"1e5 along (1,1,-1)", {far, far, -far}};
    oblique.exact = false;
    all.push_back(oblique);
    ScenePlacement tilted{"tilted 37 degrees, 1e5 along (1,1,-1)", {far, far, -far}, {1, 0.3, -2}, 37};
    tilted.exact = false;
    all.push_back(tilted);
    ScenePlacement wide{"floor 4096 wide at the origin", {0, 0, 0}};
    wide.floorHalfSize = 2048;
    all.push_back(wide);
    for (int e = 10; e <= 20; e += 5) {
        const double o = std::ldexp(1.0, e);
        ScenePlacement instance{"instanced, offset 2^" + std::to_string(e), {o, o, -o}};
        instance.instanced = true;
        all.push_back(instance);
    }
    return all;
}

TEST(ContactShadow, EveryUmbraPointShadowedAndEveryLitPointLit) {
    for (bool quadFloor : {true, false})
        for (const ScenePlacement& at : placements()) {
            if (at.instanced && !quadFloor) continue;
            const Tally t = run(at, quadFloor);
            // At 2^20 (ulp 1/8) gaps of 1 and 1/2 count (the rod's axis, 1/16 above them, rounds:
            // only its gap of 1), at the origin all fourteen.
            EXPECT_GE(t.gapsTested, 9) << at.name;
            std::printf("%-40s %s floor: %3d objects (%d contacts lost), %6d umbra points (%d lit), %5d lit points (%d shadowed)\n",
                        at.name.c_str(), quadFloor ? "quad" : "mesh", t.gapsTested, t.contactsLost, t.umbraSamples,
                        t.umbraLit, t.litSamples, t.litShadowed);
        }
}

}  // namespace
}  // namespace penumbra
