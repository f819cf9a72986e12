// Placement (geometry/placement.h), the instance transform: what it accepts, that its world
// points lie within their stated error bound (against long-double arithmetic), and the property
// the bound exists for — a ray spawned from the world point and taken back into object space
// starts on the side of the surface it left — over random rotations, scales from 1e-3 to 1e3 and
// translations up to 1e5. The identity maps rays exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/placement.h"
#include "math/float_error.h"
#include "math/transform.h"

namespace penumbra {
namespace {

using Rows = std::array<float, 12>;
using Vec3l = Vec3T<long double>;

Rows rowsOf(const Transform& t) {
    Rows rows;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) rows[4 * r + c] = t.matrix().m[r][c];
    return rows;
}

Placement place(const Rows& rows) {
    std::string problem;
    const std::optional<Placement> p = Placement::fromRows(rows, problem);
    EXPECT_TRUE(p.has_value()) << problem;
    return *p;
}

// M·x + t in long double, from the rows exactly as given.
Vec3l exactWorld(const Rows& m, const Vec3l& x) {
    return {m[0] * x.x + m[1] * x.y + m[2] * x.z + m[3], m[4] * x.x + m[5] * x.y + m[6] * x.z + m[7],
            m[8] * x.x + m[9] * x.y + m[10] * x.z + m[11]};
}

struct RandomPlacements {
    std::mt19937_64 rng{2026};
    std::uniform_real_distribution<double> unit{-1, 1};

    Vec3 direction() {
        for (;;) {
            const Vec3 v(float(unit(rng)), float(unit(rng)), float(unit(rng)));
            if (length(v) > 0.1f && length(v) <= 1) return normalize(v);
        }
    }
    Rows next() {
        const float scale = float(std::pow(10.0, 3 * unit(rng)));
        const Vec3 anisotropy(float(std::pow(2.0, unit(rng))), float(std::pow(2.0, unit(rng))), float(std::pow(2.0, unit(rng))));
        const float offset = float(std::pow(10.0, 5 * std::abs(unit(rng))));
        return rowsOf(Transform::translate(direction() * offset) * Transform::rotate(float(180 * unit(rng)), direction()) *
                      Transform::scale(anisotropy * scale));
    }
};

TEST(Placement, RefusesSingularAndIllConditionedMatrices) {
    std::string problem;
    EXPECT_FALSE(Placement::fromRows({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0}, problem));
    EXPECT_NE(problem.find("singular"), std::string::npos) << problem;
    EXPECT_FALSE(Placement::fromRows({1, 2, 3, 0, 2, 4, 6, 0, 0, 0, 1, 0}, problem));  // rank 2
    EXPECT_FALSE(Placement::fromRows({1e4f, 0, 0, 0, 0, 1e-4f, 0, 0, 0, 0, 1, 0}, problem));
    EXPECT_NE(problem.find("condition number"), std::string::npos) << problem;
    // Well enough conditioned (4e5), but tiny: the inverse exceeds float range.
    const float a = 1.2e-38f;
    EXPECT_FALSE(Placement::fromRows({a, a, 0, 0, a, a * 1.00001f, 0, 0, 0, 0, a, 0}, problem));
    EXPECT_NE(problem.find("float range"), std::string::npos) << problem;
    EXPECT_TRUE(Placement::fromRows({1e3f, 0, 0, 5, 0, 1e3f, 0, 0, 0, 0, 1e3f, 0}, problem));
    EXPECT_TRUE(Placement::fromRows({-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0}, problem));  // a mirror is fine
}

TEST(Placement, IdentityMapsRaysExactly) {
    const Placement p = place({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0});
    EXPECT_TRUE(p.isIdentity());
    const Ray ray{{0.1f, -3e5f, 7.25f}, {0.3f, -0.2f, 0.9f}, 1e-3f, 17.0f};
    const Ray o = p.objectRay(ray);
    EXPECT_EQ(o.o, ray.o);
    EXPECT_EQ(o.d, ray.d);
    EXPECT_EQ(o.tMin, ray.tMin);
    EXPECT_EQ(o.tMax, ray.tMax);
}

TEST(Placement, WorldPointsLieWithinTheirErrorBound) {
    RandomPlacements random;
    std::uniform_real_distribution<double> coordinate(-2, 2);
    for (int trial = 0; trial < 20000; ++trial) {
        const Rows rows = random.next();
        const Placement p = place(rows);
        const Vec3 x(float(coordinate(random.rng)), float(coordinate(random.rng)), float(coordinate(random.rng)));
        Vec3 w, e;
        p.pointToWorld(x, Vec3(), w, e);
        const Vec3l exact = exactWorld(rows, Vec3l(x));
        for (int i = 0; i < 3; ++i) ASSERT_LE(std::abs((long double)w[i] - exact[i]), e[i]) << "trial " << trial << " axis " << i;
    }
}

// The object-space surface is the plane through s with normal n (exactly as floats give them);
// the world hit point comes back through pointToWorld, the spawned ray goes back through
// objectRay, and must start strictly on n's side.
TEST(Placement, SpawnedRaysStartOnTheSideTheyLeave) {
    RandomPlacements random;
    std::uniform_real_distribution<double> coordinate(-2, 2);
    int failures = 0;
    for (int trial = 0; trial < 50000; ++trial) {
        const Rows rows = random.next();
        const Placement p = place(rows);
        const Vec3 s(float(coordinate(random.rng)), float(coordinate(random.rng)), float(coordinate(random.rng)));
        const Vec3 n = random.direction();
        Vec3 w, e;
        p.pointToWorld(s, Vec3(), w, e);
        const Vec3 nWorld = p.normalToWorld(n);
        Vec3 wo = random.direction();
        if (dot(wo, nWorld) < 0) wo = -wo;
        const Ray spawned{offsetRayOrigin(w, e, nWorld, wo), wo};
        const Vec3 o = p.objectRay(spawned).o;
        const long double side = dot(Vec3l(o) - Vec3l(s), Vec3l(n));
        if (!(side > 0)) ++failures;
    }
    EXPECT_EQ(failures, 0);
}

TEST(Placement, BoundsContainTheImageOfTheBox) {
    RandomPlacements random;
    std::uniform_real_distribution<double> unit(0, 1);
    const Bounds3 box{{-1, -0.5f, 0}, {2, 0.5f, 3}};
    for (int trial = 0; trial < 2000; ++trial) {
        const Rows rows = random.next();
        const Bounds3 world = place(rows).boundsToWorld(box);
        for (int k = 0; k < 16; ++k) {
            const Vec3l x(box.lo.x + (box.hi.x - box.lo.x) * (long double)unit(random.rng),
                          box.lo.y + (box.hi.y - box.lo.y) * (long double)unit(random.rng),
                          box.lo.z + (box.hi.z - box.lo.z) * (long double)(k < 8 ? (k & 1) : unit(random.rng)));
            const Vec3l y = exactWorld(rows, x);
            for (int i = 0; i < 3; ++i) {
                ASSERT_LE((long double)world.lo[i], y[i]);
                ASSERT_GE((long double)world.hi[i], y[i]);
            }
        }
    }
    EXPECT_TRUE(place(rowsOf(Transform())).boundsToWorld(Bounds3::empty()).isEmpty());
}

TEST(Placement, NormalsStayPerpendicularToTangents) {
    RandomPlacements random;
    for (int trial = 0; trial < 1000; ++trial) {
        const Placement p = place(random.next());
        const Vec3 a = random.direction(), b = random.direction();
        const Vec3 n = normalize(cross(a, b));
        const Vec3 nw = p.normalToWorld(n);
        EXPECT_NEAR(length(nw), 1.0f, 1e-6f);
        EXPECT_NEAR(dot(nw, normalize(p.vectorToWorld(a))), 0.0f, 1e-4f);
        EXPECT_NEAR(dot(nw, normalize(p.vectorToWorld(b))), 0.0f, 1e-4f);
    }
}

}  // namespace
}  // namespace penumbra
