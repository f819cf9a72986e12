"""Tests of tools/convergence.py's metrics, time-to-error interpolation, config parsing, scene
overrides, in-process and interleaved ladders, and of tools/export_pbrt.py's mapping and PFM
reader, on synthetic numpy images, ladders and scenes (no renderer); the last test renders with
penumbra and Mitsuba and is skipped without them. Run: tools/convergence.sh
--test, or inside .venv-tools `python3 -m pytest tools/test_convergence.py`."""
import csv
import importlib.util
import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import convergence as cv  # noqa: E402
import export_pbrt  # noqa: E402


def reference_image():
    rng = np.random.default_rng(7)
    return rng.uniform(0.0, 5.0, size=(12, 16, 3))


def test_identical_images_have_zero_error():
    r = reference_image()
    assert cv.rmse(r, r) == 0.0
    assert cv.relmse(r, r) == 0.0
    assert cv.smape(r, r) == 0.0


def test_known_perturbation_matches_hand_values():
    # Two pixels, grey: r = 0 and 1; x = r + 0.1 on the first pixel only.
    r = np.array([[[0.0] * 3, [1.0] * 3]])
    x = np.array([[[0.1] * 3, [1.0] * 3]])
    # relMSE: (0.1² / (0² + 0.01) + 0) / 2 = (1 + 0) / 2
    assert cv.relmse(x, r) == pytest.approx(0.5)
    # RMSE: sqrt((0.01 + 0) / 2)
    assert cv.rmse(x, r) == pytest.approx(math.sqrt(0.005))
    # SMAPE: (0.1 / (0.1 + 0 + 0.01) + 0) / 2
    assert cv.smape(x, r) == pytest.approx(0.5 * 0.1 / 0.11)


def test_relmse_of_a_uniform_relative_error():
    r = reference_image()
    x = 1.1 * r
    expected = np.mean((0.1 * r) ** 2 / (r ** 2 + 0.01))
    assert cv.relmse(x, r) == pytest.approx(expected)
    # With r ≫ 0.1 the regulariser hardly matters: close to 0.1².
    assert cv.relmse(1.1 * (r + 10.0), r + 10.0) == pytest.approx(0.01, rel=1e-3)


def test_flip_of_identical_images_is_zero():
    if cv.flip_evaluator is None:
        pytest.skip("flip_evaluator not installed")
    r = reference_image().astype(np.float32)
    assert cv.flip(r, r) == pytest.approx(0.0, abs=1e-6)


# A ladder with relMSE = c / t^p is a straight line in log-log: interpolation is exact there.
C, P = 0.2, 1.5
SECONDS = [0.5, 1.0, 2.0, 4.0, 8.0]
ERRORS = [C / t ** P for t in SECONDS]


def analytic_crossing(target):
    return (C / target) ** (1.0 / P)


@pytest.mark.parametrize("target", [0.2, 0.1, 0.03, 0.01])
def test_time_to_error_is_the_analytic_crossing(target):
    assert cv.time_to_error(SECONDS, ERRORS, target) == pytest.approx(analytic_crossing(target))


def test_time_to_error_not_reached():
    assert cv.time_to_error(SECONDS, ERRORS, 1e-3) is None


def test_time_to_error_reached_at_the_first_rung():
    assert cv.time_to_error(SECONDS, ERRORS, 1.0) == SECONDS[0]


def test_time_to_error_takes_the_first_crossing():
    # Down through 0.05 between 1 s and 2 s, back up, down again later.
    seconds, errors = [1.0, 2.0, 3.0, 4.0], [0.1, 0.01, 0.1, 0.001]
    # log 0.05 lies a fraction f of the way from log 0.1 to log 0.01; t = exp(f·log 2) from 1 s.
    f = (math.log(0.05) - math.log(0.1)) / (math.log(0.01) - math.log(0.1))
    expected = math.exp(f * math.log(2.0))
    assert cv.time_to_error(seconds, errors, 0.05) == pytest.approx(expected)


def test_config_rungs_zip_the_ladder_lists(tmp_path):
    config = tmp_path / "c.json"
    config.write_text('{"reference": {"render.spp": 64},'
                      ' "strategies": {"s": {"set": {"render.shadow_samples.max": 8},'
                      ' "ladder": {"render.spp": [1, 4], "camera.vfov": [30, 40.5]}}}}')
    reference, strategies, timing = cv.load_config(config)
    assert reference == ["render.spp=64"]
    assert timing == "render"
    assert strategies == {"s": {"renderer": "penumbra", "rungs": [
        ["render.shadow_samples.max=8", "render.spp=1", "camera.vfov=30"],
        ["render.shadow_samples.max=8", "render.spp=4", "camera.vfov=40.5"]]}}


def write_config(tmp_path, strategies):
    config = tmp_path / "c.json"
    config.write_text(json.dumps({"strategies": strategies}))
    return config


def test_config_mitsuba_strategy(tmp_path):
    config = write_config(tmp_path, {
        "p": {"renderer": "penumbra", "ladder": {"render.spp": [1]}},
        "m": {"renderer": "mitsuba", "variant": "llvm_ad_rgb", "ladder": {"spp": [1, 2, 4]}}})
    assert cv.load_config(config)[1] == {
        "p": {"renderer": "penumbra", "rungs": [["render.spp=1"]]},
        "m": {"renderer": "mitsuba", "variant": "llvm_ad_rgb", "spp": [1, 2, 4]}}


def test_config_pbrt_strategy_needs_process_timing(tmp_path):
    strategies = {"p": {"renderer": "penumbra", "ladder": {"render.spp": [1]}},
                  "b": {"renderer": "pbrt", "ladder": {"spp": [1, 4]}}}
    config = tmp_path / "c.json"
    config.write_text(json.dumps({"timing": "process_cpu", "strategies": strategies}))
    assert cv.load_config(config)[1:] == ({"p": {"renderer": "penumbra", "rungs": [["render.spp=1"]]},
                                           "b": {"renderer": "pbrt", "spp": [1, 4]}}, "process_cpu")
    with pytest.raises(SystemExit):  # pbrt prints no render time: "render" timing cannot hold it
        cv.load_config(write_config(tmp_path, strategies))


@pytest.mark.parametrize("spec", [
    {"renderer": "pbrt", "ladder": {"spp": [0]}},
    {"renderer": "pbrt", "ladder": {"render.spp": [1]}},
    {"renderer": "pbrt", "variant": "x", "ladder": {"spp": [1]}},
    {"renderer": "mitsuba", "ladder": {"spp": [1]}},                                      # no variant
    {"renderer": "mitsuba", "variant": "scalar_rgb", "ladder": {"render.spp": [1]}},      # not spp
    {"renderer": "mitsuba", "variant": "scalar_rgb", "ladder": {"spp": []}},
    {"renderer": "mitsuba", "variant": "scalar_rgb", "ladder": {"spp": [1, 0]}},
    {"renderer": "mitsuba", "variant": "scalar_rgb", "ladder": {"spp": 4}},
    {"renderer": "mitsuba", "variant": "scalar_rgb", "ladder": {"spp": [1]},
     "set": {"render.spp": 2}},                                                           # no "set"
    {"renderer": "cycles", "ladder": {"render.spp": [1]}},
])
def test_config_rejects_a_bad_strategy(tmp_path, spec):
    with pytest.raises(SystemExit):
        cv.load_config(write_config(tmp_path, {"s": spec}))


def test_apply_override_like_penumbra_set():
    scene = {"film": {"width": 200}, "lights": [{"radiance": [1, 1, 1]}], "render": 3}
    for assignment in ["film.width=512", "film.crop_window=null", "lights.0.radiance=[2,2,2]",
                       "camera.vfov=30.5", "output.path=x.exr", "render.spp=4"]:
        cv.apply_override(scene, assignment)
    assert scene == {"film": {"width": 512, "crop_window": None},
                     "lights": [{"radiance": [2, 2, 2]}],
                     "camera": {"vfov": 30.5},      # a missing key becomes an object
                     "output": {"path": "x.exr"},   # not JSON: a plain string
                     "render": {"spp": 4}}          # a scalar on the path becomes an object


def test_ladder_rows_take_the_median_time_and_the_first_image():
    ref = reference_image()
    calls = []

    def render(spp):  # the first call of a rung has the rung's error, later ones a larger one
        calls.append(spp)
        repeat = calls.count(spp)
        return ref + 0.1 * repeat / spp, [5.0, 1.0, 2.0][repeat - 1] * spp

    rows = cv.ladder_rows("m", [1, 4], render, 3, ref)
    assert calls == [1, 1, 1, 4, 4, 4]
    assert [(r["strategy"], r["settings"], r["seconds"], r["rays"]) for r in rows] == [
        ("m", "spp=1", 2.0, None), ("m", "spp=4", 8.0, None)]
    for row, spp in zip(rows, [1, 4]):
        assert row["relmse"] == pytest.approx(cv.relmse(ref + 0.1 / spp, ref))
        assert row["rmse"] == pytest.approx(0.1 / spp)


def test_ladder_rows_reject_an_image_unlike_the_reference():
    ref = reference_image()
    with pytest.raises(SystemExit):
        cv.ladder_rows("m", [1], lambda spp: (ref[:-1], 1.0), 1, ref)


def test_interleaved_runs_round_after_round_and_takes_medians():
    ref = reference_image()
    calls = []

    def rung(name, times):
        def run():
            calls.append(name)
            return times[calls.count(name) - 1], 7
        return name, "spp=1", run, lambda: ref * 1.1

    rows = cv.interleaved([rung("a", [3.0, 1.0, 2.0]), rung("b", [9.0, 8.0, 7.0])], 3, ref)
    assert calls == ["a", "b"] * 3  # a change of load during the runs hits both alike
    assert [(r["strategy"], r["seconds"], r["rays"]) for r in rows] == [("a", 2.0, 7), ("b", 8.0, 7)]
    assert rows[0]["relmse"] == pytest.approx(cv.relmse(ref * 1.1, ref))


def test_pixels_cost_subtracts_the_one_pixel_run():
    assert cv.pixels_cost(1.25, 0.25, "x") == 1.0
    with pytest.raises(SystemExit):
        cv.pixels_cost(0.2, 0.25, "x")


# A portrait 3×5 film, one quad light and one sphere: every number the exporter maps.
TINY_SCENE = {
    "film": {"width": 3, "height": 5},
    "camera": {"position": [0, 1, -4], "look_at": [0, 1, 0], "vfov": 60},
    "render": {"spp": 10, "max_depth": 2},
    "materials": {"glass": {"type": "glass", "ior": 1.33}},
    "lights": [{"type": "quad", "corner": [-1, 3, -1], "edge_u": [2, 0, 0], "edge_v": [0, 0, 1],
                "radiance": [5, 6, 7]}],
    "objects": [{"type": "sphere", "center": [0.5, 1, 0.25], "radius": 0.75, "material": "glass"}],
}


def test_export_pbrt_maps_camera_film_sampler_light_and_sphere():
    lines = export_pbrt.pbrt_scene(json.loads(json.dumps(TINY_SCENE)), "x.pfm").splitlines()
    # pbrt's fov is the shorter (horizontal) axis' angle: tan(fov/2) = tan(30°)·3/5.
    fov = 2 * math.degrees(math.atan(math.tan(math.radians(30)) * 3 / 5))
    assert lines[1:4] == ["Scale -1 1 1", "LookAt 0 1 -4  0 1 0  0 1 0",
                          f'Camera "perspective" "float fov" [ {fov:.9g} ]']
    assert 'Film "image" "integer xresolution" [ 3 ] "integer yresolution" [ 5 ] "string filename" "x.pfm"' in lines
    # 10 spp: Penumbra's grid nx = 3, ny = 4 (12 samples); max_depth 2 bounces: pbrt's maxdepth 3.
    assert 'Sampler "stratified" "integer xsamples" [ 3 ] "integer ysamples" [ 4 ] "bool jitter" "true"' in lines
    assert 'Integrator "whitted" "integer maxdepth" [ 3 ]' in lines
    assert '  AreaLightSource "diffuse" "rgb L" [ 5 6 7 ]' in lines
    # The light's triangles run corner, +u, +u+v, +v: counter-clockwise about u × v (−y, down).
    assert '    "point P" [ -1 3 -1 1 3 -1 1 3 0 -1 3 0 ]' in lines
    assert '    "integer indices" [ 0 1 2 0 2 3 ]' in lines
    sphere = lines.index('  Translate 0.5 1 0.25')
    assert lines[sphere - 1] == '  Material "glass" "float index" [ 1.33 ] "rgb Kr" [ 1 1 1 ] "rgb Kt" [ 1 1 1 ]'
    assert lines[sphere + 1] == '  Shape "sphere" "float radius" [ 0.75 ]'


def test_export_pbrt_cone_mesh_lies_on_the_cone():
    scene = {"objects": [{"type": "cone", "base": [1, 0, 0], "top": [1, 2, 0], "base_radius": 0.5,
                          "top_radius": 0, "caps": False}]}
    lines = export_pbrt.pbrt_scene(scene, "x.pfm", cone_segments=64).splitlines()
    points = next(line for line in lines if '"point P"' in line)
    p = np.array([float(v) for v in points.split("[")[1].split("]")[0].split()]).reshape(-1, 3)
    # Every vertex at radius 0.5·(1 − y/2) from the axis x = 1, z = 0.
    assert np.allclose(np.hypot(p[:, 0] - 1, p[:, 2]), 0.5 * (1 - p[:, 1] / 2), atol=1e-7)
    assert not any('Shape "cone"' in line for line in lines)
    analytic = export_pbrt.pbrt_scene(scene, "x.pfm", analytic_cones=True)
    assert 'Shape "cone" "float radius" [ 0.5 ] "float height" [ 2 ]' in analytic


@pytest.mark.parametrize("change, key", [
    (lambda s: s["materials"].update(glass={"type": "plastic"}), "materials.glass"),
    (lambda s: s["materials"]["glass"].update(bump={"texture": "t"}), "materials.glass.bump"),
    (lambda s: s["materials"]["glass"].update(absorption=[0.5, 1, 1]), "materials.glass.absorption"),
    (lambda s: s["objects"].append({"type": "mesh", "file": "a.obj"}), "objects.1"),
    (lambda s: s["lights"].append({"type": "spot"}), "lights.1"),
    (lambda s: s["objects"][0].update(material="missing"), "objects.0.material"),
])
def test_export_pbrt_names_the_key_it_cannot_export(change, key):
    scene = json.loads(json.dumps(TINY_SCENE))
    change(scene)
    with pytest.raises(export_pbrt.ExportError, match=key.replace(".", r"\.")):
        export_pbrt.pbrt_scene(scene, "x.pfm")


def test_read_pfm_puts_the_top_row_first(tmp_path):
    image = np.arange(2 * 3 * 3, dtype="<f4").reshape(2, 3, 3)  # rows top to bottom
    path = tmp_path / "x.pfm"
    path.write_bytes(b"PF\n3 2\n-1\n" + image[::-1].tobytes())  # PFM: bottom row first
    assert np.array_equal(export_pbrt.read_pfm(path), image)


def test_mitsuba_strategy_converges_to_the_penumbra_reference(tmp_path):
    """End to end at 32×24: a Mitsuba ladder against a Penumbra reference of the same scene (with
    the film size set by --set) gets closer with more samples and ends close to it."""
    penumbra = cv.ROOT / "build" / "penumbra"
    if importlib.util.find_spec("mitsuba") is None or not penumbra.exists():
        pytest.skip("needs mitsuba in the venv and build/penumbra")
    config = tmp_path / "c.json"
    config.write_text(json.dumps({
        "reference": {"render.spp": 256},
        "strategies": {"m": {"renderer": "mitsuba", "variant": "llvm_ad_rgb",
                             "ladder": {"spp": [4, 256]}}}}))
    cv.main(["convergence.py", str(cv.ROOT / "scenes" / "compare_cylinders.json"),
             "--config", str(config), "--set", "film.width=32", "--set", "film.height=24",
             "--repeats", "1", "--out-dir", str(tmp_path / "out"), "--penumbra", str(penumbra)])
    with open(tmp_path / "out" / "convergence.csv") as f:
        relmse = [float(row["relmse"]) for row in csv.DictReader(f)]
    assert relmse[1] < relmse[0] / 10
    assert relmse[1] < 1e-3
    assert "JIT warm-up" in (tmp_path / "out" / "convergence.md").read_text()
