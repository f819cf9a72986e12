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
3. Writes OUT/convergence.csv, OUT/convergence.png (relMSE against seconds, log-log, one curve
   per strategy) and OUT/convergence.md (time to error per strategy, then every render);
   OUT is out/convergence/<scene stem>/ unless --out-dir says otherwise.

Time: the median of the repeats, all runs with the same thread count (-t; Dr.Jit's for Mitsuba).
Penumbra: `seconds.render` from its --stats JSON (rendering only: no loading, BVH build or
writing). Mitsuba: wall clock of mi.render(scene, spp=N, seed=--seed) and the conversion of its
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
import shlex
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

import export_mitsuba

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


def load_config(path):
    """(reference overrides, {strategy: spec}) from the JSON config; a spec is
    {"renderer": "penumbra", "rungs": [rung overrides, ...]} or
    {"renderer": "mitsuba", "variant": name, "spp": [spp, ...]}."""
    config = json.loads(Path(path).read_text())
    unknown = set(config) - {"reference", "strategies"}
    if unknown or "strategies" not in config:
        sys.exit(f"{path}: needs \"strategies\" and allows \"reference\"; unknown: {sorted(unknown)}")
    reference = [override(k, v) for k, v in config.get("reference", {}).items()]
    strategies = {name: strategy(path, name, spec) for name, spec in config["strategies"].items()}
    return reference, strategies


def strategy(path, name, spec):
    renderer = spec.get("renderer", "penumbra")
    if renderer == "penumbra":
        return {"renderer": "penumbra", "rungs": strategy_rungs(path, name, spec)}
    if renderer == "mitsuba":
        return mitsuba_strategy(path, name, spec)
    sys.exit(f"{path}: strategy {name}: renderer must be \"penumbra\" or \"mitsuba\", not {renderer!r}")


def mitsuba_strategy(path, name, spec):
    ladder = spec.get("ladder")
    spp = ladder["spp"] if isinstance(ladder, dict) and list(ladder) == ["spp"] else None
    if (set(spec) != {"renderer", "variant", "ladder"} or not isinstance(spec["variant"], str)
            or not isinstance(spp, list) or not spp or not all(isinstance(n, int) and n > 0 for n in spp)):
        sys.exit(f"{path}: strategy {name}: a Mitsuba strategy is {{\"renderer\": \"mitsuba\", "
                 f"\"variant\": NAME, \"ladder\": {{\"spp\": [positive integers]}}}}")
    return {"renderer": "mitsuba", "variant": spec["variant"], "spp": spp}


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

def render(penumbra, scene, exr, overrides, threads):
    """Renders scene to exr with the overrides; returns penumbra's stats (--stats JSON)."""
    stats = exr.with_suffix(".stats.json")
    cmd = [str(penumbra), str(scene), "-o", str(exr), "-t", str(threads), "--quiet",
           f"--stats={stats}"]
    for o in overrides:
        cmd += ["--set", o]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.exit(f"convergence: render failed ({proc.returncode}): {shlex.join(cmd)}\n{proc.stderr}")
    return json.loads(stats.read_text())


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
    record = {"key": key, "stats": render(args.penumbra, args.scene, exr, overrides, args.threads)}
    record_path.write_text(json.dumps(record, indent=2, sort_keys=True) + "\n")
    return read_rgb(exr), record


def errors(image, ref):
    return {"rmse": rmse(image, ref), "relmse": relmse(image, ref), "smape": smape(image, ref),
            "flip": flip(image, ref)}


def measure(args, exr, overrides, ref):
    """One rung: renders it --repeats times; a CSV row (less strategy and settings)."""
    runs = [render(args.penumbra, args.scene, exr, overrides, args.threads)
            for _ in range(args.repeats)]
    return {"seconds": statistics.median(r["seconds"]["render"] for r in runs),
            "rays": runs[0]["rays"]["total"], **errors(read_rgb(exr), ref)}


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


def write_plot(path, rows, targets, title):
    import matplotlib  # here, so that the metrics import with numpy alone
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 5))
    for name in dict.fromkeys(r["strategy"] for r in rows):
        mine = [r for r in rows if r["strategy"] == name]
        ax.loglog([r["seconds"] for r in mine], [r["relmse"] for r in mine], "o-", label=name)
    for target in targets:
        ax.axhline(target, color="grey", linestyle="--", linewidth=0.8)
    ax.set_xlabel("render time (s)")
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


def markdown(args, command, rows, strategies, ref_record, ref_config, mitsuba_runs):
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
        f"- seconds: Penumbra's `seconds.render`, median of {args.repeats} runs; errors against the "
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
    lines += [
        "",
        "## Seconds to reach relMSE",
        "",
        "| strategy | " + " | ".join(f"relMSE {t:g}" for t in args.targets) + " |",
        "|---|" + "---|" * len(args.targets),
    ]
    for name in strategies:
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
    ref_config, strategies = load_config(args.config)
    outdir = args.out_dir or ROOT / "out" / "convergence" / args.scene.stem
    (outdir / "renders").mkdir(parents=True, exist_ok=True)

    ref_overrides = args.set + ref_config + [f"render.seed={args.reference_seed}"] + TOOL_OVERRIDES
    ref, ref_record = reference(args, outdir, ref_overrides)

    rows, mitsuba_runs = [], {}
    for name, spec in strategies.items():
        if spec["renderer"] == "mitsuba":
            print(f"convergence: {name} (Mitsuba) spp {spec['spp']}", file=sys.stderr)
            mitsuba_rows, mitsuba_runs[name] = measure_mitsuba(args, outdir, name, spec, ref)
            rows += mitsuba_rows
            continue
        for i, settings in enumerate(spec["rungs"]):
            print(f"convergence: {name} {' '.join(settings)}", file=sys.stderr)
            overrides = args.set + settings + [f"render.seed={args.seed}"] + TOOL_OVERRIDES
            exr = outdir / "renders" / f"{name}-{i:02d}.exr"
            rows.append({"strategy": name, "settings": " ".join(settings),
                         **measure(args, exr, overrides, ref)})

    write_csv(outdir / "convergence.csv", rows)
    width, height = ref_record["stats"]["image"]["width"], ref_record["stats"]["image"]["height"]
    write_plot(outdir / "convergence.png", rows, args.targets,
               f"{args.scene.name}, {width}×{height}, {args.threads} threads")
    table = markdown(args, command, rows, strategies, ref_record, ref_config, mitsuba_runs)
    (outdir / "convergence.md").write_text(table)
    if args.markdown_out:
        args.markdown_out.parent.mkdir(parents=True, exist_ok=True)
        args.markdown_out.write_text(table)
    print(table)
    print(f"convergence: wrote {outdir}/convergence.{{csv,png,md}}", file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv)
