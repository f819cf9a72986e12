// What a new analytic shape costs, shown by a shape of the test's own: an axis-aligned box, its
// pure maths (the members AnalyticShapes<Shape> asks for: geometry/analytic_shapes.h), a table
// and a parser registered at run time as the object type "box" — nothing in accel/, integrator/
// or tools/. The box then renders like a built-in shape: seen from above under a quad light, with
// the ratio estimator, its lit top face shows exactly ρ/π·E (E by Lambert's polygon formula,
// averaged over each pixel), its depth is the camera's distance to it, and the summary counts it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/shape_frame.h"
#include "math/float_error.h"
#include "math/polygon_moments.h"
#include "scene/registry.h"
#include "support/render_text.h"

namespace penumbra {
namespace {

// The solid box centre ± halfSize, axis-aligned. (u, v) are the hit face's two other
// coordinates scaled to [0, 1] (in x, y, z order); the face is the one its normal names.
struct AxisBox {
    static constexpr const char* kKind = "boxes";
    ShapeFrame local;  // the world axes at the centre
    Vec3d halfSize;

    Bounds3 bounds() const { return roundOutward(local.centre - halfSize, local.centre + halfSize, maxComponent(halfSize)); }

    // The first crossing of the box's surface with tMin < t < tMax, in double about the centre.
    bool crossing(const Ray& ray, float& t, int& axis, double& side) const {
        const Vec3d o = Vec3d(ray.o) - local.centre, d(ray.d);
        double enter = -INFINITY, exit = INFINITY;
        int enterAxis = 0, exitAxis = 0;
        for (int a = 0; a < 3; ++a) {
            if (d[a] == 0) {
                if (std::abs(o[a]) > halfSize[a]) return false;
                continue;
            }
            double t0 = (-halfSize[a] - o[a]) / d[a], t1 = (halfSize[a] - o[a]) / d[a];
            if (t0 > t1) std::swap(t0, t1);
            if (t0 > enter) enter = t0, enterAxis = a;
            if (t1 < exit) exit = t1, exitAxis = a;
        }
        if (!(enter <= exit)) return false;
        for (const auto& [tc, a] : {std::pair{enter, enterAxis}, std::pair{exit, exitAxis}}) {
            t = float(tc);
            if (t > ray.tMin && t < ray.tMax) {
                axis = a;
                side = o[a] + tc * d[a] > 0 ? 1 : -1;
                return true;
            }
        }
        return false;
    }
    bool intersect(const Ray& ray, ShapeHit& hit) const {
        float t;
        int axis;
        double side;
        if (!crossing(ray, t, axis, side)) return false;
        const Vec3d p = Vec3d(ray.o) - local.centre + Vec3d(ray.d) * double(t);
        const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3, u = std::min(a1, a2), v = std::max(a1, a2);
        Vec3 n;
        n[axis] = float(side);
        hit = {t, n, float((p[u] / halfSize[u] + 1) / 2), float((p[v] / halfSize[v] + 1) / 2)};
        return true;
    }
    bool occluded(const Ray& ray) const {
        float t;
        int axis;
        double side;
        return crossing(ray, t, axis, side);
    }
    ShapeSurface surface(const Ray& ray, const ShapeHit& hit) const {
        const int axis = std::abs(hit.ng.x) > 0.5f ? 0 : std::abs(hit.ng.y) > 0.5f ? 1 : 2;
        const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3, u = std::min(a1, a2), v = std::max(a1, a2);
        LocalSurface s;
        s.p[axis] = hit.ng[axis] > 0 ? halfSize[axis] : -halfSize[axis];
        s.p[u] = (2 * double(std::clamp(hit.u, 0.0f, 1.0f)) - 1) * halfSize[u];
        s.p[v] = (2 * double(std::clamp(hit.v, 0.0f, 1.0f)) - 1) * halfSize[v];
        s.n[axis] = hit.ng[axis] > 0 ? 1 : -1;
        s.dpdu[u] = 2 * halfSize[u];
        s.dpdv[v] = 2 * halfSize[v];
        s.u = hit.u;
        s.v = hit.v;
        return local.toWorld(s, maxComponent(halfSize), ray.d);
    }
};

const TypeSpec kBoxSpec{"object", "box", "axis-aligned box (a test's own shape)",
                        {Param::vector("min").required().means("the corner of smallest coordinates"),
                         Param::vector("max").required().means("the opposite corner"), materialParam(),
                         objectNameParam()}};

void parseBox(Params& object, SceneBuilder& builder) {
    const Vec3 lo = object.vector("min"), hi = object.vector("max");
    if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z)) object.fail("min must be below max on every axis");
    const Vec3d centre = (Vec3d(lo) + Vec3d(hi)) * 0.5;
    builder.shapes<AxisBox>().add({ShapeFrame::worldAxes(centre), Vec3d(hi) - centre}, builder.material(object),
                                   builder.object(object));
}

// Registered for the test's lifetime only.
struct RegisteredBox {
    RegisteredBox() { objectTypes()["box"] = {&kBoxSpec, parseBox}; }
    ~RegisteredBox() { objectTypes().erase("box"); }
};

const char* kBoxScene = R"({
  "film": {"width": 24, "height": 24},
  "camera": {"position": [0.05, 1.5, 0.02], "look_at": [0.05, 0, 0.02], "up": [0, 0, 1], "vfov": 40},
  "render": {"spp": 16, "estimator": "ratio"},
  "output": {"aovs": ["depth"]},
  "materials": {"white": {"type": "matte", "color": 1}},
  "lights": [{"type": "quad", "corner": [-1, 2, -1], "edge_u": [2, 0, 0], "edge_v": [0, 0, 2], "radiance": 1}],
  "objects": [
    {"type": "quad", "corner": [-10, 0, -10], "edge_u": [0, 0, 20], "edge_v": [20, 0, 0]},
    {"type": "box", "min": [-0.5, 0, -0.5], "max": [0.5, 0.5, 0.5], "material": "white"}]})";

TEST(CustomShape, ATestOnlyShapeRegisteredFromTestsRenders) {
    const RegisteredBox registered;
    const Rendered r = renderText(kBoxScene, {}, 2);
    ASSERT_EQ(r.scene.scene.geometries.size(), 3u);  // the light's face, the floor, the boxes
    EXPECT_STREQ(r.scene.scene.geometries[2]->kind(), "boxes");
    EXPECT_EQ(r.scene.scene.geometries[2]->primitiveCount(), 1u);

    const PerspectiveCamera camera(r.scene.camera, 24, 24);
    const std::vector<Vec3d> light = {{-1, 2, -1}, {1, 2, -1}, {1, 2, 1}, {-1, 2, 1}};
    int boxPixels = 0;
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 24; ++x) {
            // Where the pixel's rays meet the top face's plane y = 0.5, by the camera alone.
            double sum = 0;
            bool allOnTop = true;
            const int n = 8;
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    const Ray ray = camera.generateRay(float(x + (i + 0.5) / n), float(y + (j + 0.5) / n));
                    const double t = (0.5 - double(ray.o.y)) / double(ray.d.y);
                    const Vec3d p = Vec3d(ray.o) + Vec3d(ray.d) * t;
                    allOnTop = allOnTop && std::abs(p.x) < 0.49 && std::abs(p.z) < 0.49;
                    sum += polygonProjectedSolidAngle(p, {0, 1, 0}, light) / M_PI;
                }
            if (!allOnTop) continue;
            ++boxPixels;
            // The pixel's 16 stratified camera samples against an 8×8 quadrature of the same
            // closed form differ by at most 6e-4 relative (measured): 2e-3 leaves room for that,
            // not for a wrong 1/π, cosine or pdf.
            const double expected = sum / (n * n);
            EXPECT_NEAR(r.film->rgb(x, y).g, expected, 2e-3 * expected) << x << ", " << y;
            EXPECT_NEAR(r.film->depthBuffer()[size_t(y * 24 + x)], 1.0, 1e-5) << x << ", " << y;
        }
    EXPECT_EQ(boxPixels, 24 * 24);  // the box's top fills the view
}

TEST(CustomShape, ItsParameterTableIsEnforcedLikeABuiltInOne) {
    const RegisteredBox registered;
    try {
        loadSceneFromText(R"({"objects": [{"type": "box", "min": [0,0,0], "mxa": [1,1,1]}]})", "box.json", ".");
        FAIL() << "no error";
    } catch (const SceneError& e) {
        EXPECT_STREQ(e.what(),
                     "box.json:1:53: /objects/0/mxa: unknown key \"mxa\" (did you mean \"max\"?) (\"max\" is required here)");
    }
}

}  // namespace
}  // namespace penumbra
