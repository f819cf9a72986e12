// The analytic shapes against their own tessellations, rendered: a cone, a cylinder lying on the
// floor and a sphere under one quad light, rendered once with the analytic shapes (Embree user
// geometry calling geometry/<shape>.cpp) and again with each shape replaced by the inscribed mesh
// of geometry/tessellate.h at 64, 256, 1024 and 4096 triangles per shape. The meshes are traced
// by Embree's own watertight triangle intersector and shaded with their facet normals, so nothing
// of the analytic intersection code is on the reference side: only vertex positions (points of
// the true surface, checked in base/tessellate_test.cpp) connect the two. Every random number is
// a function of (pixel, sample, dimension, seed), so with the same seed both renders take the
// same camera and shadow samples and the noise cancels wherever the geometry agrees; what is
// left is the tessellation's error, which must fall with every refinement.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "accel/accel.h"
#include "geometry/tessellate.h"
#include "geometry/triangle_mesh.h"
#include "integrator/renderer.h"
#include "scene/loader.h"

namespace penumbra {
namespace {

struct FrustumSpec {
    Vec3 base, top;
    float baseRadius, topRadius;
    const char* material;
};
const FrustumSpec kCone{{-1.5f, 0, 0.3f}, {-1.5f, 1.6f, 0.3f}, 0.6f, 0.15f, "red"};
const FrustumSpec kCylinder{{-0.4f, 0.4f, -0.9f}, {0.6f, 0.4f, -1.5f}, 0.4f, 0.4f, "blue"};
const Vec3 kSphereCentre{1.5f, 0.55f, 0.3f};
constexpr float kSphereRadius = 0.55f;

const int kTriangles[] = {64, 256, 1024, 4096};  // per shape

const char* kSceneHead = R"({
  "film": {"width": 96, "height": 72},
  "camera": {"position": [0, 2.2, -5.5], "look_at": [0, 0.7, 0], "vfov": 40},
  "render": {"spp": 4, "seed": 7, "shadow_samples": {"min": 16, "max": 16}},
  "materials": {
    "floor": {"type": "matte", "color": 0.7},
    "red":   {"type": "matte", "color": [0.8, 0.3, 0.2]},
    "blue":  {"type": "matte", "color": [0.25, 0.4, 0.8]},
    "white": {"type": "matte", "color": 0.8}
  },
  "lights": [{"type": "quad", "corner": [-1.5, 4, -1.5], "edge_u": [3, 0, 0], "edge_v": [0, 0, 1.5], "radiance": 5}],
  "objects": [
    {"type": "quad", "corner": [-8, 0, -8], "edge_u": [0, 0, 16], "edge_v": [16, 0, 0], "material": "floor"})";

std::string vec(const Vec3& v) {
    std::ostringstream s;
    s << std::setprecision(9) << '[' << v.x << ", " << v.y << ", " << v.z << ']';
    return s.str();
}

std::string analyticObjects() {
    std::ostringstream s;
    s << std::setprecision(9);
    s << ",\n    {\"type\": \"cone\", \"base\": " << vec(kCone.base) << ", \"top\": " << vec(kCone.top)
      << ", \"base_radius\": " << kCone.baseRadius << ", \"top_radius\": " << kCone.topRadius
      << ", \"material\": \"" << kCone.material << "\"}";
    s << ",\n    {\"type\": \"cylinder\", \"base\": " << vec(kCylinder.base) << ", \"top\": " << vec(kCylinder.top)
      << ", \"radius\": " << kCylinder.baseRadius << ", \"material\": \"" << kCylinder.material << "\"}";
    s << ",\n    {\"type\": \"sphere\", \"center\": " << vec(kSphereCentre) << ", \"radius\": " << kSphereRadius
      << ", \"material\": \"white\"}";
    return s.str();
}

LoadedScene load(const std::string& objects) {
    return loadSceneFromText(std::string(kSceneHead) + objects + "]}", "shape_render.json", ".");
}

uint32_t materialIndex(const RenderScene& scene, const std::string& name) {
    for (size_t i = 0; i < scene.materialNames.size(); ++i)
        if (scene.materialNames[i] == name) return uint32_t(i);
    ADD_FAILURE() << "no material " << name;
    return 0;
}

void addMesh(RenderScene& scene, const Tessellation& t, const std::string& material) {
    auto mesh = std::make_unique<TriangleMesh>();
    mesh->positions = t.positions;
    mesh->indices = t.indices;
    mesh->material = materialIndex(scene, material);
    scene.geometries.push_back(std::move(mesh));
}

struct Tessellated {
    LoadedScene scene;
    double maxError = 0;  // the largest of the three shapes', scene units
};

Tessellated tessellatedScene(int triangles) {
    Tessellated t{load(""), 0};
    const Tessellation cone = tessellateCone(kCone.base, kCone.top, kCone.baseRadius, kCone.topRadius, true, triangles);
    const Tessellation cylinder = tessellateCylinder(kCylinder.base, kCylinder.top, kCylinder.baseRadius, true, triangles);
    const Tessellation sphere = tessellateSphere(kSphereCentre, kSphereRadius, triangles);
    addMesh(t.scene.scene, cone, kCone.material);
    addMesh(t.scene.scene, cylinder, kCylinder.material);
    addMesh(t.scene.scene, sphere, "white");
    t.maxError = std::max({cone.maxError, cylinder.maxError, sphere.maxError});
    return t;
}

std::unique_ptr<Film> render(const LoadedScene& s) {
    const Accel accel(s.scene.geometries);
    const PerspectiveCamera camera(s.camera, s.film.width, s.film.height);
    auto film = std::make_unique<Film>(s.film.width, s.film.height, s.film.window, s.output.aovs);
    renderImage(s.scene, accel, camera, s.render, *film);
    return film;
}

struct Difference {
    double meanAbs = 0;       // mean over pixels of the channel-averaged |a - b|
    double fractionOver = 0;  // fraction of pixels where that exceeds kPixelThreshold
};
constexpr double kPixelThreshold = 0.02;  // radiance; the lit floor is about 0.3

Difference difference(const Film& a, const Film& b) {
    const PixelBounds& w = a.dataWindow();
    Difference d;
    int over = 0;
    for (int y = w.y0; y < w.y1; ++y)
        for (int x = w.x0; x < w.x1; ++x) {
            const Color e = a.rgb(x, y) - b.rgb(x, y);
            const double v = (std::abs(e.r) + std::abs(e.g) + std::abs(e.b)) / 3;
            d.meanAbs += v;
            over += v > kPixelThreshold;
        }
    const double pixels = double(w.width()) * w.height();
    d.meanAbs /= pixels;
    d.fractionOver = over / pixels;
    return d;
}

TEST(ShapeRender, TessellationsConvergeToTheAnalyticShapes) {
    const std::unique_ptr<Film> analytic = render(load(analyticObjects()));
    Difference previous{INFINITY, INFINITY};
    for (int triangles : kTriangles) {
        const Tessellated t = tessellatedScene(triangles);
        const Difference d = difference(*analytic, *render(t.scene));
        testing::Test::RecordProperty("mean_abs_" + std::to_string(triangles), std::to_string(d.meanAbs));
        testing::Test::RecordProperty("fraction_over_" + std::to_string(triangles), std::to_string(d.fractionOver));
        EXPECT_LT(d.meanAbs, previous.meanAbs) << triangles << " triangles, max error " << t.maxError;
        EXPECT_LE(d.fractionOver, previous.fractionOver) << triangles << " triangles, max error " << t.maxError;
        previous = d;
    }
    // The finest meshes are at most 0.0013 units (the sphere's maxError; 0.02 px here) inside the
    // true surfaces. Calibration of what such an offset shows: scaling the analytic sphere's
    // radius by 1.003 (0.0017 units) instead gives mean 1.4e-4 and 4 pixels over the threshold
    // against the 4096-triangle render, by 1.01 (0.0055 units) 2.5e-4 and 11 pixels; the finest
    // meshes themselves give 1.0e-4 and 1 pixel. The bounds lie between: an analytic shape off by
    // more than about half a percent of its size, or shaded with wrong normals, fails.
    EXPECT_LT(previous.meanAbs, 1.5e-4);
    EXPECT_LE(previous.fractionOver, 0.001);  // 7 of 6912 pixels
}
}  // namespace
}  // namespace penumbra
