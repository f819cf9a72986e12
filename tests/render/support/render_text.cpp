#include "support/render_text.h"

#include "accel/accel.h"
#include "core/parallel.h"
#include "integrator/target_error.h"

namespace penumbra {

Rendered renderText(const std::string& json, const std::vector<std::string>& overrides, int threads) {
    Rendered r;
    r.scene = loadSceneFromText(json, "test.json", PENUMBRA_SOURCE_DIR "/scenes", overrides);
    const ThreadLimit limit(threads);
    const Accel accel(r.scene.scene.geometries);
    const PerspectiveCamera camera(r.scene.camera, r.scene.film.width, r.scene.film.height);
    r.film = std::make_unique<Film>(r.scene.film.width, r.scene.film.height, r.scene.film.window, r.scene.output.aovs,
                                    r.scene.scene.lightGroupNames);
    r.stats = r.scene.render.targetError > 0 ? renderToTarget(r.scene.scene, accel, camera, r.scene.render, *r.film)
                                             : renderImage(r.scene.scene, accel, camera, r.scene.render, *r.film);
    return r;
}

Vec3d floorPoint(const PerspectiveCamera& camera, double px, double py) {
    const Ray ray = camera.generateRay(float(px), float(py));
    const double t = -double(ray.o.y) / double(ray.d.y);
    return Vec3d(ray.o) + Vec3d(ray.d) * t;
}

}  // namespace penumbra
