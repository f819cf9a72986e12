#!/usr/bin/env python3
"""Speed against error: renders a scene along ladders of sampling settings and measures how
fast each strategy approaches a high-sample reference.

Run it through tools/convergence.sh (which makes the venv); `--help` lists the options.

What it does, for one scene:
1. Renders a reference with the config's "reference" overrides and its own seed
   (--reference-seed, distinct from the ladder's --seed so that no random number is shared).
   It is cached as OUT/reference.exr with OUT/reference.json, keyed by the scene file's bytes,
   every override passed and the renderer's version; reruns with the same key skip it
   (--fresh-reference forces it: a renderer change that keeps the version does not).
2. Renders every rung of every strategy of the config --repeats times. A strategy is
       "name": {"set": {"key.path": value, ...},           # overrides of every rung (optional)
                "ladder": {"render.spp": [1, 2, 4, ...]}}   # rung i sets each key to its i-th value
   Lists under "ladder" must have equal lengths. Values are JSON, passed as --set key=value.
   Override order (later wins): --set globals, the strategy's "set", the rung, then the tool's
   own (seed, float RGBA output without AOVs or preview).
   A Mitsuba 3 strategy renders the scene as tools/export_mitsuba.py converts it (direct
   integrator, independent sampler), after applying the --set globals as penumbra does:
       "name": {"renderer": "mitsuba", "variant": "llvm_ad_rgb",   # or e.g. "scalar_rgb"
                "ladder": {"spp": [1, 2, 4, ...]}}
   It runs in this process against the same reference: the variant is set (llvm_ad_rgb falls
   back to scalar_rgb where it does not render, as tools/compare_mitsuba.py decides; the
   report says which ran), the scene is loaded once, one mi.render at the first rung's spp
   warms up the JIT (reported, not counted), then every rung is timed --repeats times.
   A pbrt-v3 strategy renders the scene as tools/export_pbrt.py converts it (Whitted
   integrator, stratified sampler with Penumbra's grid, cones as fine meshes), after the --set
   globals, with the binary of --pbrt or $PENUMBRA_PBRT (skipped, and the report says so,
   without one; pbrt-v3 is not in Debian, README "Against pbrt-v3"):
       "name": {"renderer": "pbrt", "ladder": {"spp": [1, 2, 4, ...]}}
   pbrt-v3 prints no render time with --quiet, so a config with pbrt strategies must say
   "timing": "process_cpu" (below), which times Penumbra's strategies the same way.
   The --repeats runs of the Penumbra and pbrt rungs are interleaved: round after round through
   every rung of every strategy, so that a change of the machine's load hits all alike.
3. Writes OUT/convergence.csv, OUT/convergence.png (relMSE against seconds, log-log, one curve
   per strategy) and OUT/convergence.md (time to error per strategy, then every render);
   OUT is out/convergence/<scene stem>/ unless --out-dir says otherwise.

Time: the median of the repeats, all runs with the same thread count (-t; Dr.Jit's for Mitsuba).
The config's "timing" says how Penumbra and pbrt are timed:
- "render" (the default): Penumbra's `seconds.render` from its --stats JSON (rendering only: no
  loading, BVH build or writing);
- "process_cpu": the CPU time (user + system, of the process and its threads) of the renderer's
  whole process minus that of the same command rendering one pixel (film.pixel_bounds [0,1,0,1]):
  what is left is the cost of the pixels (no start-up, parsing, BVH build), measured as work, so
  that it holds on a loaded machine where wall clocks wait for the CPU. Penumbra then writes
  uncompressed EXR, pbrt PFM.
Mitsuba: wall clock of mi.render(scene, spp=N, seed=--seed) and the conversion of its
result to a numpy array (which waits for the kernel). Rays: penumbra's `rays.total` (n/a for
Mitsuba). Errors are of the first run (the renderers are deterministic for a seed).

Metrics, over every pixel and the R, G, B channels of x (the render) and r (the reference),
both scene-linear radiance in W·sr⁻¹·m⁻²:
- RMSE   = sqrt(mean((x − r)²)), in radiance units;
- relMSE = mean((x − r)² / (r² + 0.01)), dimensionless (0.01 keeps dark pixels from dominating);
- SMAPE  = mean(|x − r| / (|x| + |r| + 0.01)), dimensionless, in [0, 1);
- FLIP   = mean HDR-FLIP error (NVIDIA's flip-evaluator, default viewing conditions and exposure
           range from the reference), in [0, 1]; "n/a" when flip_evaluator is not importable.
Time to error: the seconds at which a strategy's relMSE first reaches a target (--targets),
interpolated linearly in (log seconds, log relMSE) between the two bracketing rungs, in ladder
order; "≤ t" when the first rung is already there, "not reached" when no rung is.
"""
import argparse
import csv
import hashlib
import json
import math
import os
import resource
import shlex
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

import export_mitsuba
import export_pbrt

try:
    import flip_evaluator
except ImportError:
    flip_evaluator = None

ROOT = Path(__file__).resolve().parent.parent
EPSILON = 0.01  # the relMSE and SMAPE regulariser, in radiance² and radiance units
TOOL_OVERRIDES = ["output.format=float", "output.aovs=[]", "output.preview=null"]
CSV_COLUMNS = ["strategy", "settings", "seconds", "rays", "rmse", "relmse", "smape", "flip"]


# ---- metrics (x: render, r: reference; arrays of the same shape, RGB) ----------------------

def rmse(x, r):
    return float(np.sqrt(np.mean((x - r) ** 2)))


def relmse(x, r):
    return float(np.mean((x - r) ** 2 / (r ** 2 + EPSILON)))


def smape(x, r):
    return float(np.mean(np.abs(x - r) / (np.abs(x) + np.abs(r) + EPSILON)))


def flip(x, r):
    """Mean HDR-FLIP error, or None without flip_evaluator."""
    if flip_evaluator is None:
        return None
    _, mean, _ = flip_evaluator.evaluate(r.astype(np.float32), x.astype(np.float32), "HDR",
                                         applyMagma=False)
    return float(mean)


def time_to_error(seconds, errors, target):
    """Seconds at which the ladder (seconds[i], errors[i]) first reaches errors <= target,
    log-log interpolated between the bracketing rungs; seconds[0] if the first rung is already
    there, None if no rung is. Errors must be positive."""
    for i, error in enumerate(errors):
        if error <= target:
            if i == 0:
                return seconds[0]
            t0, t1, e0, e1 = seconds[i - 1], seconds[i], errors[i - 1], error
            f = (math.log(target) - math.log(e0)) / (math.log(e1) - math.log(e0))
            return math.exp(math.log(t0) + f * (math.log(t1) - math.log(t0)))
    return None


# ---- configuration -------------------------------------------------------------------------

def override(key, value):
    return f"{key}={json.dumps(value, separators=(',', ':'))}"


TIMINGS = ("render", "process_cpu")


def load_config(path):
    """(reference overrides, {strategy: spec}, timing) from the JSON config; a spec is
    {"renderer": "penumbra", "rungs": [rung overrides, ...]},
    {"renderer": "mitsuba", "variant": name, "spp": [spp, ...]} or
    {"renderer": "pbrt", "spp": [spp, ...]}; timing is one of TIMINGS."""
    config = json.loads(Path(path).read_text())
    unknown = set(config) - {"reference", "strategies", "timing"}
    if unknown or "strategies" not in config:
        sys.exit(f"{path}: needs \"strategies\" and allows \"reference\" and \"timing\"; "
                 f"unknown: {sorted(unknown)}")
    timing = config.get("timing", "render")
    if timing not in TIMINGS:
        sys.exit(f"{path}: \"timing\" must be one of {list(TIMINGS)}, not {timing!r}")
    reference = [override(k, v) for k, v in config.get("reference", {}).items()]
    strategies = {name: strategy(path, name, spec) for name, spec in config["strategies"].items()}
    renderers = {spec["renderer"] for spec in strategies.values()}
    if "pbrt" in renderers and timing != "process_cpu":
        sys.exit(f"{path}: pbrt-v3 prints no render time: a config with pbrt strategies needs "
                 f"\"timing\": \"process_cpu\"")
    if "mitsuba" in renderers and timing != "render":
        sys.exit(f"{path}: Mitsuba renders in this process: its strategies need \"timing\": \"render\"")
    return reference, strategies, timing


def strategy(path, name, spec):
    renderer = spec.get("renderer", "penumbra")
    if renderer == "penumbra":
        return {"renderer": "penumbra", "rungs": strategy_rungs(path, name, spec)}
    if renderer == "mitsuba":
        return mitsuba_strategy(path, name, spec)
    if renderer == "pbrt":
        return pbrt_strategy(path, name, spec)
    sys.exit(f"{path}: strategy {name}: renderer must be \"penumbra\", \"mitsuba\" or \"pbrt\", "
             f"not {renderer!r}")


def spp_ladder(spec):
    """The positive integers of spec's {"ladder": {"spp": [...]}}, or None."""
    ladder = spec.get("ladder")
    spp = ladder["spp"] if isinstance(ladder, dict) and list(ladder) == ["spp"] else None
    ok = isinstance(spp, list) and spp and all(isinstance(n, int) and n > 0 for n in spp)
    return spp if ok else None


def mitsuba_strategy(path, name, spec):
    spp = spp_ladder(spec)
    if set(spec) != {"renderer", "variant", "ladder"} or not isinstance(spec["variant"], str) or spp is None:
        sys.exit(f"{path}: strategy {name}: a Mitsuba strategy is {{\"renderer\": \"mitsuba\", "
                 f"\"variant\": NAME, \"ladder\": {{\"spp\": [positive integers]}}}}")
    return {"renderer": "mitsuba", "variant": spec["variant"], "spp": spp}


def pbrt_strategy(path, name, spec):
    spp = spp_ladder(spec)
    if set(spec) != {"renderer", "ladder"} or spp is None:
        sys.exit(f"{path}: strategy {name}: a pbrt strategy is {{\"renderer\": \"pbrt\", "
                 f"\"ladder\": {{\"spp\": [positive integers]}}}}")
    return {"renderer": "pbrt", "spp": spp}


def strategy_rungs(path, name, spec):
    unknown = set(spec) - {"renderer", "set", "ladder"}
    if unknown or "ladder" not in spec:
        sys.exit(f"{path}: strategy {name}: needs \"ladder\" and allows \"set\" and \"renderer\"; "
                 f"unknown: {sorted(unknown)}")
    common = [override(k, v) for k, v in spec.get("set", {}).items()]
    ladder = spec["ladder"]
    lengths = {len(values) for values in ladder.values()}
    if len(lengths) != 1 or 0 in lengths:
        sys.exit(f"{path}: strategy {name}: ladder lists must be non-empty and of equal length")
    return [common + [override(k, values[i]) for k, values in ladder.items()]
            for i in range(lengths.pop())]


# ---- rendering -----------------------------------------------------------------------------

def run_process(cmd, cwd=None):
    """Runs cmd to completion; its CPU seconds (user + system, all its threads)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        sys.exit(f"convergence: render failed ({proc.returncode}): {shlex.join(cmd)}\n{proc.stderr}")
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def render(penumbra, scene, exr, overrides, threads):
    """Renders scene to exr with the overrides; (penumbra's stats (--stats JSON), the process'
    CPU seconds)."""
    stats = exr.with_suffix(".stats.json")
    cmd = [str(penumbra), str(scene), "-o", str(exr), "-t", str(threads), "--quiet",
           f"--stats={stats}"]
    for o in overrides:
        cmd += ["--set", o]
    cpu = run_process(cmd)
    return json.loads(stats.read_text()), cpu


def read_rgb(exr):
    import OpenEXR  # here, so that the metrics import with numpy alone
    with OpenEXR.File(str(exr)) as f:
        return f.channels()["RGBA"].pixels[..., :3].astype(np.float64)


def penumbra_version(penumbra):
    return subprocess.run([str(penumbra), "--version"], capture_output=True, text=True,
                          check=True).stdout.strip()


def reference(args, outdir, overrides):
    """The reference image and its record {"key", "stats"}, rendered unless cached."""
    exr, record_path = outdir / "reference.exr", outdir / "reference.json"
    key = {"scene": str(args.scene),
           "scene_sha256": hashlib.sha256(Path(args.scene).read_bytes()).hexdigest(),
           "overrides": overrides, "penumbra": penumbra_version(args.penumbra)}
    if not args.fresh_reference and exr.exists() and record_path.exists():
        record = json.loads(record_path.read_text())
        if record["key"] == key:
            print(f"convergence: reference cached ({exr})", file=sys.stderr)
            return read_rgb(exr), record
    record_path.unlink(missing_ok=True)  # never a record beside an image it does not describe
    print(f"convergence: rendering the reference ({' '.join(overrides)})", file=sys.stderr)
    record = {"key": key, "stats": render(args.penumbra, args.scene, exr, overrides, args.threads)[0]}
    record_path.write_text(json.dumps(record, indent=2, sort_keys=True) + "\n")
    return read_rgb(exr), record


def errors(image, ref):
    return {"rmse": rmse(image, ref), "relmse": relmse(image, ref), "smape": smape(image, ref),
            "flip": flip(image, ref)}


# "process_cpu" timing subtracts the same command rendering this one pixel.
ONE_PIXEL = ["film.crop_window=null", "film.pixel_bounds=[0,1,0,1]"]


def pixels_cost(cpu, setup, command):
    if cpu <= setup:
        sys.exit(f"convergence: {command}: the one-pixel run took as long as the rung "
                 f"({setup:.3f} s ≥ {cpu:.3f} s CPU); give the ladder more samples")
    return cpu - setup


def penumbra_rung(args, exr, overrides, timing):
    """(run, image) of a Penumbra rung: run() renders it once -> (seconds, rays)."""
    if timing == "process_cpu":
        overrides = overrides + ['output.compression="none"']

    def run():
        stats, cpu = render(args.penumbra, args.scene, exr, overrides, args.threads)
        if timing == "render":
            return stats["seconds"]["render"], stats["rays"]["total"]
        _, setup = render(args.penumbra, args.scene, exr.with_name(exr.stem + "-pixel.exr"),
                          overrides + ONE_PIXEL, args.threads)
        return pixels_cost(cpu, setup, exr.stem), stats["rays"]["total"]

    return run, lambda: read_rgb(exr)


def pbrt_rung(args, workdir, scene, stem, spp):
    """(run, image) of a pbrt-v3 rung: writes its scene and its one-pixel twin into workdir;
    run() renders both once -> (seconds, None)."""
    def export(name, scene):
        text = export_pbrt.pbrt_scene(scene, f"{name}.pfm", spp)
        (workdir / f"{name}.pbrt").write_text(text)
        return [str(args.pbrt), "--nthreads", str(args.threads), "--quiet", f"{name}.pbrt"]

    one_pixel = json.loads(json.dumps(scene))
    for assignment in ONE_PIXEL:
        apply_override(one_pixel, assignment)
    full, pixel = export(stem, scene), export(f"{stem}-pixel", one_pixel)

    def run():
        cpu, setup = run_process(full, cwd=workdir), run_process(pixel, cwd=workdir)
        return pixels_cost(cpu, setup, f"pbrt {stem}"), None

    return run, lambda: export_pbrt.read_pfm(workdir / f"{stem}.pfm")


def pbrt_input(args, name):
    """The scene with the --set globals applied, for export_pbrt; its warnings are printed."""
    scene = export_mitsuba.read_scene(args.scene)
    for assignment in args.set:
        apply_override(scene, assignment)
    try:
        export_pbrt.pbrt_scene(scene, "check.pfm", 1,
                               warn=lambda message: print(f"convergence: {name}: {message}", file=sys.stderr))
    except export_pbrt.ExportError as e:
        sys.exit(f"convergence: {name}: {args.scene}: {e}")
    return scene


def interleaved(rungs, repeats, ref):
    """CSV rows of the rungs [(strategy, settings, run, image)], run() called `repeats` times
    round after round through all rungs (a change of load hits all alike); seconds are the
    median, rays and errors those of the first run and of the image (renders are deterministic)."""
    runs = [[] for _ in rungs]
    for repeat in range(repeats):
        for (name, settings, run, _), mine in zip(rungs, runs):
            print(f"convergence: {name} {settings} (run {repeat + 1} of {repeats})", file=sys.stderr)
            mine.append(run())
    rows = []
    for (name, settings, _, image), mine in zip(rungs, runs):
        x = image()
        if x.shape != ref.shape:
            sys.exit(f"convergence: {name}: image {x.shape} unlike the reference's {ref.shape}")
        rows.append({"strategy": name, "settings": settings, "rays": mine[0][1],
                     "seconds": statistics.median(seconds for seconds, _ in mine), **errors(x, ref)})
    return rows


def apply_override(scene, assignment):
    """key.path=value applied to a parsed scene as penumbra's --set does: the value is JSON or
    else a plain string; a number indexes an array; a missing or non-container key becomes an
    object. (Penumbra has already checked the assignment when it rendered the reference.)"""
    path, _, text = assignment.partition("=")
    try:
        value = json.loads(text)
    except json.JSONDecodeError:
        value = text
    *parents, last = path.split(".")
    node = scene
    for key in parents:
        if isinstance(node, list):
            node = node[int(key)]
        else:
            if not isinstance(node.get(key), (dict, list)):
                node[key] = {}
            node = node[key]
    node[int(last) if isinstance(node, list) else last] = value


def ladder_rows(name, ladder, render, repeats, ref):
    """CSV rows of a strategy rendered in this process: render(spp) -> (image, seconds) is called
    `repeats` times per rung; seconds are the median, errors those of the first image."""
    rows = []
    for spp in ladder:
        runs = [render(spp) for _ in range(repeats)]
        image = np.asarray(runs[0][0], dtype=np.float64)
        if image.shape != ref.shape:
            sys.exit(f"convergence: {name}: image {image.shape} unlike the reference's {ref.shape}")
        rows.append({"strategy": name, "settings": f"spp={spp}", "rays": None,
                     "seconds": statistics.median(seconds for _, seconds in runs),
                     **errors(image, ref)})
    return rows


def measure_mitsuba(args, outdir, name, spec, ref):
    """A Mitsuba strategy: (CSV rows, {"variant", "why", "version", "load", "warmup"})."""
    try:
        import compare_mitsuba  # here: it needs OpenEXR, and Mitsuba to choose the variant
        import drjit as dr
        import mitsuba as mi
    except ImportError as e:
        sys.exit(f"convergence: {name}: {e} (tools/compare_mitsuba.sh installs Mitsuba into .venv-tools)")
    # "llvm_ad_rgb" means: that variant where it renders, else scalar_rgb ("auto" there).
    variant, why = compare_mitsuba.choose_variant(
        "auto" if spec["variant"] == "llvm_ad_rgb" else spec["variant"])
    mi.set_variant(variant)
    mi.set_log_level(mi.LogLevel.Warn)
    dr.set_thread_count(args.threads)
    scene = export_mitsuba.read_scene(args.scene)
    for assignment in args.set:
        apply_override(scene, assignment)
    start = time.perf_counter()
    loaded = mi.load_dict(export_mitsuba.mitsuba_dict(args.scene, outdir / "mitsuba", scene=scene))
    load = time.perf_counter() - start

    def timed(spp):
        return compare_mitsuba.timed_render(mi, loaded, spp, args.seed)

    _, warmup = timed(spec["spp"][0])
    rows = ladder_rows(name, spec["spp"], timed, args.repeats, ref)
    return rows, {"variant": variant, "why": why, "version": mi.__version__, "load": load,
                  "warmup": warmup}


# ---- reports -------------------------------------------------------------------------------

def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=CSV_COLUMNS, lineterminator="\n")
        writer.writeheader()
        for row in rows:
            writer.writerow({**row, **{k: "n/a" for k in ("rays", "flip") if row[k] is None}})


def write_plot(path, rows, targets, title, xlabel="render time (s)"):
    import matplotlib  # here, so that the metrics import with numpy alone
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 5))
    for name in dict.fromkeys(r["strategy"] for r in rows):
        mine = [r for r in rows if r["strategy"] == name]
        ax.loglog([r["seconds"] for r in mine], [r["relmse"] for r in mine], "o-", label=name)
    for target in targets:
        ax.axhline(target, color="grey", linestyle="--", linewidth=0.8)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("relMSE")
    ax.set_title(title)
    ax.grid(True, which="both", linewidth=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def format_time_to_error(mine, target):
    seconds, errors = [r["seconds"] for r in mine], [r["relmse"] for r in mine]
    t = time_to_error(seconds, errors, target)
    if t is None:
        return "not reached"
    return f"≤ {t:.3g}" if errors[0] <= target else f"{t:.3g}"


def machine():
    model = next((line.split(":", 1)[1].strip()
                  for line in Path("/proc/cpuinfo").read_text().splitlines()
                  if line.startswith("model name")), "unknown CPU")
    return f"{len(os.sched_getaffinity(0))} cores (nproc), {model}"


def seconds_line(args, timing):
    if timing == "render":
        return f"Penumbra's `seconds.render`, median of {args.repeats} runs"
    return (f"CPU time (user + system) of the renderer's whole process minus that of the same "
            f"command rendering one pixel (`{' '.join(ONE_PIXEL)}`): the pixels' cost without "
            f"start-up, parsing or BVH build, the same for Penumbra and pbrt-v3; median of "
            f"{args.repeats} runs, interleaved round after round through all rungs")


def markdown(args, command, rows, strategies, ref_record, ref_config, timing, mitsuba_runs, load):
    ref_stats = ref_record["stats"]
    width, height = ref_stats["image"]["width"], ref_stats["image"]["height"]
    lines = [
        f"# Speed against error: {args.scene}",
        "",
        f"- command: `{command}`",
        f"- machine: {machine()}; {ref_record['key']['penumbra']}; {args.threads} threads",
        f"- image: {width}×{height}; global overrides: `{' '.join(args.set) or 'none'}`",
        f"- reference: `{' '.join(ref_config)}`, seed {args.reference_seed} "
        f"({ref_stats['image']['spp']} spp used, {ref_stats['seconds']['render']:.1f} s); "
        f"ladder seed {args.seed}",
        f"- load average (1, 5, 15 min) before and after the ladders: {load[0]}, {load[1]}",
        f"- seconds: {seconds_line(args, timing)}; errors against the "
        f"reference over R, G, B: relMSE = mean((x−r)²/(r²+0.01)), SMAPE = "
        f"mean(|x−r|/(|x|+|r|+0.01)), RMSE in W·sr⁻¹·m⁻², mean HDR-FLIP",
    ]
    for name, run in mitsuba_runs.items():
        lines.append(
            f"- {name}: Mitsuba {run['version']} `{run['variant']}` ({run['why']}), scene from "
            f"tools/export_mitsuba.py (`direct` integrator, independent sampler), Dr.Jit "
            f"{args.threads} threads, seed {args.seed}; scene load {run['load']:.2f} s, JIT warm-up "
            f"(first mi.render, {strategies[name]['spp'][0]} spp, not counted) {run['warmup']:.2f} s; "
            f"seconds: wall clock of mi.render and the conversion to numpy, median of "
            f"{args.repeats} runs")
    for name, spec in strategies.items():
        if spec["renderer"] != "pbrt":
            continue
        if args.pbrt is None:
            lines.append(f"- {name}: skipped, no pbrt-v3 binary (--pbrt or $PENUMBRA_PBRT)")
            continue
        lines.append(
            f"- {name}: pbrt-v3 `{args.pbrt}`, scene from tools/export_pbrt.py (`whitted` integrator, "
            f"maxdepth = max_depth + 1; `stratified` sampler on Penumbra's nx×ny grid, box filter; cones "
            f"as {export_pbrt.CONE_SEGMENTS}-segment meshes), `--nthreads {args.threads} --quiet`, PFM output")
    lines += [
        "",
        "## Seconds to reach relMSE",
        "",
        "| strategy | " + " | ".join(f"relMSE {t:g}" for t in args.targets) + " |",
        "|---|" + "---|" * len(args.targets),
    ]
    for name in dict.fromkeys(r["strategy"] for r in rows):
        mine = [r for r in rows if r["strategy"] == name]
        lines.append(f"| {name} | " + " | ".join(format_time_to_error(mine, t)
                                                 for t in args.targets) + " |")
    lines += ["", "## Renders", "",
              "| strategy | settings | seconds | Mrays | RMSE | relMSE | SMAPE | FLIP |",
              "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        flip_cell = "n/a" if r["flip"] is None else f"{r['flip']:.4f}"
        rays_cell = "n/a" if r["rays"] is None else f"{r['rays'] / 1e6:.2f}"
        lines.append(f"| {r['strategy']} | `{r['settings']}` | {r['seconds']:.4g} | "
                     f"{rays_cell} | {r['rmse']:.3e} | {r['relmse']:.3e} | "
                     f"{r['smape']:.3e} | {flip_cell} |")
    return "\n".join(lines) + "\n"


# ---- main ----------------------------------------------------------------------------------

def parse_args(argv):
    build = Path(os.environ.get("PENUMBRA_BUILD_DIR", ROOT / "build"))
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scene", type=Path)
    p.add_argument("--config", type=Path, default=ROOT / "tools" / "convergence_default.json",
                   help="strategies and reference (default: tools/convergence_default.json)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override for every render, the reference included (repeatable)")
    p.add_argument("--repeats", type=int, default=3, help="timing runs per rung (median)")
    p.add_argument("-t", "--threads", type=int, default=2,
                   help="penumbra -t for every render (and Dr.Jit's thread count for Mitsuba)")
    p.add_argument("--seed", type=int, default=0, help="render.seed of the ladder renders")
    p.add_argument("--reference-seed", type=int, default=1, help="render.seed of the reference")
    p.add_argument("--targets", type=lambda s: [float(v) for v in s.split(",")],
                   default=[1e-2, 1e-3], help="relMSE targets, comma-separated (1e-2,1e-3)")
    p.add_argument("--out-dir", type=Path, help="default: out/convergence/<scene stem>/")
    p.add_argument("--markdown-out", type=Path, help="also write the markdown table here")
    p.add_argument("--penumbra", type=Path, default=build / "penumbra", help="renderer binary")
    p.add_argument("--pbrt", type=Path, default=os.environ.get("PENUMBRA_PBRT") or None,
                   help="pbrt-v3 binary for \"renderer\": \"pbrt\" strategies (default: $PENUMBRA_PBRT; "
                        "without one they are skipped)")
    p.add_argument("--fresh-reference", action="store_true", help="re-render a cached reference")
    args = p.parse_args(argv)
    if args.seed == args.reference_seed:
        p.error("--seed and --reference-seed must differ (the errors would be correlated)")
    if args.repeats < 1:
        p.error("--repeats must be at least 1")
    return args


def main(argv):
    args = parse_args(argv[1:])
    command = shlex.join([os.path.relpath(argv[0])] + argv[1:])
    ref_config, strategies, timing = load_config(args.config)
    outdir = args.out_dir or ROOT / "out" / "convergence" / args.scene.stem
    (outdir / "renders").mkdir(parents=True, exist_ok=True)
    if args.pbrt is not None and not os.access(args.pbrt, os.X_OK):
        sys.exit(f"convergence: --pbrt {args.pbrt}: not an executable")

    ref_overrides = args.set + ref_config + [f"render.seed={args.reference_seed}"] + TOOL_OVERRIDES
    ref, ref_record = reference(args, outdir, ref_overrides)

    load_before = " ".join(f"{x:.2f}" for x in os.getloadavg())
    rows_of, mitsuba_runs, rungs = {}, {}, []
    for name, spec in strategies.items():
        if spec["renderer"] == "mitsuba":
            print(f"convergence: {name} (Mitsuba) spp {spec['spp']}", file=sys.stderr)
            rows_of[name], mitsuba_runs[name] = measure_mitsuba(args, outdir, name, spec, ref)
        elif spec["renderer"] == "pbrt":
            if args.pbrt is None:
                print(f"convergence: {name} skipped: no pbrt-v3 binary (--pbrt or $PENUMBRA_PBRT)",
                      file=sys.stderr)
                continue
            workdir = outdir / "pbrt"
            workdir.mkdir(exist_ok=True)
            scene = pbrt_input(args, name)
            rungs += [(name, f"spp={spp}", *pbrt_rung(args, workdir, scene, f"{name}-{i:02d}", spp))
                      for i, spp in enumerate(spec["spp"])]
        else:
            for i, settings in enumerate(spec["rungs"]):
                overrides = args.set + settings + [f"render.seed={args.seed}"] + TOOL_OVERRIDES
                exr = outdir / "renders" / f"{name}-{i:02d}.exr"
                rungs.append((name, " ".join(settings), *penumbra_rung(args, exr, overrides, timing)))
    for row in interleaved(rungs, args.repeats, ref):
        rows_of.setdefault(row["strategy"], []).append(row)
    rows = [row for name in strategies for row in rows_of.get(name, [])]
    load = (load_before, " ".join(f"{x:.2f}" for x in os.getloadavg()))

    write_csv(outdir / "convergence.csv", rows)
    width, height = ref_record["stats"]["image"]["width"], ref_record["stats"]["image"]["height"]
    write_plot(outdir / "convergence.png", rows, args.targets,
               f"{args.scene.name}, {width}×{height}, {args.threads} threads",
               "render time (s)" if timing == "render" else "CPU seconds less a one-pixel run")
    table = markdown(args, command, rows, strategies, ref_record, ref_config, timing, mitsuba_runs, load)
    (outdir / "convergence.md").write_text(table)
    if args.markdown_out:
        args.markdown_out.parent.mkdir(parents=True, exist_ok=True)
        args.markdown_out.write_text(table)
    print(table)
    print(f"convergence: wrote {outdir}/convergence.{{csv,png,md}}", file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv)
