// RenderScene: the flattened, read-only scene the integrator renders, built once by the
// loader from a scene file. World space, scene units. Geometry is grouped by primitive kind
// (one array per kind) so that the acceleration module builds one Embree geometry per kind
// or mesh, never one per primitive. Materials and lights are referenced by index.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "camera/camera.h"
#include "geometry/cone.h"
#include "geometry/cylinder.h"
#include "geometry/disk.h"
#include "geometry/parallelogram.h"
#include "geometry/sphere.h"
#include "lights/light.h"
#include "lights/quad_light.h"
#include "materials/material.h"

namespace penumbra {

struct TriangleMesh {
    Transform objectFromWorld;       // the inverse of the file's placement; textures live in object space
    std::vector<Vec3> positions;     // world space
    std::vector<Vec3> normals;       // per vertex, empty when the file has none
    std::vector<uint32_t> indices;   // three per triangle
    uint32_t material = 0;
    size_t triangleCount() const { return indices.size() / 3; }
};

struct QuadObject {
    Parallelogram shape;
    uint32_t material = 0;
};

// All primitives of one analytic shape type, in compact arrays (one Embree geometry each).
template <typename Shape>
struct ShapeSet {
    std::vector<Shape> shapes;
    std::vector<uint32_t> materials;  // per shape
    size_t size() const { return shapes.size(); }
    void add(const Shape& shape, uint32_t material) {
        shapes.push_back(shape);
        materials.push_back(material);
    }
};

// A light with a surface that camera and reflection rays can hit (the quad light's quad).
struct EmitterQuad {
    Parallelogram shape;
    uint32_t light = 0;  // index into RenderScene::lights
};

// Defaults are the measured winners of tools/speed_vs_error.sh (tools/reports/convergence_*.md):
// a fixed 8 rays reached every error target sooner than 4, 16, the seed's adaptive 4…64 and
// the ratio estimator.
struct ShadowSampling {
    int minSamples = 8;   // per quad light per shading point; even, >= 2
    int maxSamples = 8;   // even, >= minSamples
    float tolerance = 0.05f;
    bool ratioEstimator = false;  // Heitz et al. 2018: exact unshadowed light per lobe × sampled visibility
};

enum class CameraSampling { Stratified, Sobol };

// Adaptive anti-aliasing: a pixel takes rounds of `spp` camera samples until the standard
// error of its luminance is at most targetError × its mean (and at least 1e-3 absolute), or
// maxSpp samples.
struct AdaptiveSampling {
    bool enabled = false;
    int maxSpp = 256;
    float targetError = 0.02f;
};

struct RenderSettings {
    int spp = 16;
    int maxDepth = 8;               // specular bounces followed
    float throughputCutoff = 1e-3f; // paths whose weight falls below this are not traced
    uint64_t seed = 0;
    int tileSize = 16;
    ShadowSampling shadow;
    LightSampling lightSampling = LightSampling::Area;
    CameraSampling cameraSampling = CameraSampling::Stratified;
    AdaptiveSampling adaptive;
};

struct RenderScene {
    std::vector<std::unique_ptr<Material>> materials;
    std::vector<std::string> materialNames;
    std::vector<std::unique_ptr<Light>> lights;
    std::vector<TriangleMesh> meshes;
    std::vector<QuadObject> quads;
    ShapeSet<Cylinder> cylinders;
    ShapeSet<Cone> cones;
    ShapeSet<Sphere> spheres;
    ShapeSet<Disk> disks;
    std::vector<EmitterQuad> emitters;
};

}  // namespace penumbra
