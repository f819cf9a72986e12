"""Tests of tools/convergence.py's metrics, time-to-error interpolation, config parsing, scene
overrides and in-process ladders, on synthetic numpy images and ladders (no renderer); the last
test renders with penumbra and Mitsuba and is skipped without them. Run: tools/convergence.sh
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
    reference, strategies = cv.load_config(config)
    assert reference == ["render.spp=64"]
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


@pytest.mark.parametrize("spec", [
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
