#!/usr/bin/env python3
"""Thread scaling past this machine, and the scheduling choices measured on it.

    python3 tools/scaling predict [--scenes S...] [--tile-sizes 8,16,32] [--repeats 3] [--set KEY=VALUE ...]
    python3 tools/scaling choices [--scenes S...] [--repeats 3] [--set KEY=VALUE ...]

`predict` renders each scene at each tile size on 1 and on 2 threads (--trace, --stats; the
runs interleaved, 1 and 2 taking turns, so a change in the machine's load hits both), replays
the 1-thread trace's per-tile costs through the scheduler model (model.py: greedy dynamic
assignment in the order the tiles ran, plus the serial phases as measured), checks its
2-thread prediction against the 2-thread measurement (medians), and predicts the speed-up and
efficiency of the render phase and of the whole process at 4 … 256 threads, with the tail and
the serial fraction that limit them. It writes tools/reports/scaling.md (the tables and the
command) and tools/reports/scaling.png (the plot; needs matplotlib).

`choices` measures the scheduling settings on 2 threads — tile size at the default order and
partitioner, then every render.tile_order × render.partitioner at the default tile size — in
rounds (each round renders every setting once, in turn), and reports the median render time
of each against the current defaults, as tools/reports/scheduling.md.

Timed runs hold /tmp/penumbra-measure.lock (as tools/integrator_bench.sh does), so they never
overlap another measurement. Render times are the --stats `seconds.render` of each process.
"""
import argparse
import fcntl
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import model  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent.parent
SCENES = ["scenes/default.json", "scenes/cones.json", "scenes/specular.json", "scenes/large.json"]
THREADS = [1, 2, 4, 8, 16, 32, 64, 128, 256]
ORDERS = ["scanline", "spiral", "morton", "hilbert", "cost"]
PARTITIONERS = ["simple", "auto", "static", "queue"]
LOCK = "/tmp/penumbra-measure.lock"


def render(args, scene, threads, settings, trace=None):
    """One penumbra process; returns (its --stats, its trace or None, its wall seconds)."""
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [args.penumbra, scene, "-q", "-t", str(threads), "-o", f"{tmp}/out.exr", f"--stats={tmp}/s.json",
               "--set", "output.preview=null"]
        for s in args.set + settings:
            cmd += ["--set", s]
        if trace:
            cmd += ["--trace", f"{tmp}/t.json"]
        start = time.perf_counter()
        subprocess.run(cmd, check=True, cwd=ROOT)
        wall = time.perf_counter() - start
        stats = json.loads(Path(f"{tmp}/s.json").read_text())
        return stats, json.loads(Path(f"{tmp}/t.json").read_text()) if trace else None, wall


def tile_costs(trace):
    """Per-tile seconds (by tile number) and the order the tiles started in, from a 1-thread trace."""
    tiles = [e for e in trace["traceEvents"] if e.get("cat") == "tile"]
    costs = [0.0] * (1 + max(e["args"]["tile"] for e in tiles))
    for e in tiles:
        costs[e["args"]["tile"]] = e["dur"] * 1e-6
    order = [e["args"]["tile"] for e in sorted(tiles, key=lambda e: e["ts"])]
    return costs, order


def serial_seconds(stats):
    s = stats["seconds"]
    return s["load"] + s["build"] + s["write"]


def machine():
    cpu = "unknown"
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
    return f"{os.cpu_count()} CPUs, {cpu}, load average before: {' '.join(Path('/proc/loadavg').read_text().split()[:3])}"


def command_line():
    return "python3 tools/scaling " + " ".join(sys.argv[1:])


def predict_command(args):
    rows, validation, plot = [], [], {}
    for scene in args.scenes:
        for size in args.tile_sizes:
            settings = [f"render.tile_size={size}"]
            one, two = [], []
            for _ in range(args.repeats):  # 1 and 2 threads take turns
                one.append(render(args, scene, 1, settings, trace=True))
                two.append(render(args, scene, 2, settings))
            one.sort(key=lambda r: r[0]["seconds"]["render"])
            stats1, trace1, _ = one[len(one) // 2]  # the median run's trace
            t1 = stats1["seconds"]["render"]
            t2 = statistics.median(r[0]["seconds"]["render"] for r in two)
            wall1 = statistics.median(r[2] for r in one)
            wall2 = statistics.median(r[2] for r in two)
            costs, order = tile_costs(trace1)
            serial = serial_seconds(stats1)
            p2 = model.predict(costs, 2, serial, order, t1)
            validation.append((scene, size, len(costs), t1, t2, p2.render, p2.render / t2 - 1, t1 / t2, wall1 / wall2))
            for threads in THREADS:
                p = model.predict(costs, threads, serial, order, t1)
                lpt = model.predict(costs, threads, serial, model.largest_first(costs), t1)
                rows.append((scene, size, threads, len(costs) / threads, p, lpt, serial / (serial + t1)))
                plot.setdefault((scene, size), []).append((threads, p.efficiency_render, p.efficiency_total))
            print(f"scaling: {scene} tile {size}: 1 thread {t1:.3f} s, 2 threads {t2:.3f} s (x{t1 / t2:.3f}), "
                  f"predicted {p2.render:.3f} s ({100 * (p2.render / t2 - 1):+.1f} %)", file=sys.stderr)
    write_scaling_report(args, rows, validation, plot)


def write_scaling_report(args, rows, validation, plot):
    out = ROOT / "tools" / "reports"
    lines = ["# Thread scaling: measured at 1 and 2 threads, predicted beyond", "",
             f"Command: `{command_line()}`, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}.",
             f"Machine: {machine()}.", "",
             "Per-tile costs come from the 1-thread `--trace` (the run with the median render time of "
             f"{args.repeats}); the model (tools/scaling/model.py) replays them in the order they ran with greedy "
             "dynamic assignment and adds the serial phases (load, build, write) as measured at 1 thread.", "",
             "## Validation at 2 threads (render phase, medians)", "",
             "| scene | tile | tiles | 1 thread s | 2 threads s | predicted 2 s | error | 1→2 render | 1→2 process |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for scene, size, tiles, t1, t2, p2, err, sp, spw in validation:
        lines.append(f"| `{scene}` | {size} | {tiles} | {t1:.3f} | {t2:.3f} | {p2:.3f} | {100 * err:+.1f} % | "
                     f"{sp:.3f}× | {spw:.3f}× |")
    lines += ["", "## Predicted efficiency (speed-up / threads)", "",
              "render: the render phase in the measured tile order; LPT: the same tiles largest first (an oracle "
              "for `tile_order: cost`); process: with the serial phases; tail: from the first idle thread to the "
              "end, as a share of the predicted render time.", "",
              "| scene | tile | threads | tiles/thread | render | LPT | process | tail | serial share at 1 thread |",
              "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for scene, size, threads, per, p, lpt, serial_share in rows:
        if threads < 4:
            continue
        lines.append(f"| `{scene}` | {size} | {threads} | {per:.1f} | {100 * p.efficiency_render:.1f} % | "
                     f"{100 * lpt.efficiency_render:.1f} % | {100 * p.efficiency_total:.1f} % | "
                     f"{100 * p.tail / p.render:.1f} % | {100 * serial_share:.2f} % |")
    (out / "scaling.md").write_text("\n".join(lines) + "\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("scaling: no matplotlib, no plot", file=sys.stderr)
        return
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    for (scene, size), points in sorted(plot.items()):
        t = [p[0] for p in points]
        label = f"{Path(scene).stem}, tile {size}"
        axes[0].plot(t, [100 * p[1] for p in points], marker="o", ms=3, label=label)
        axes[1].plot(t, [100 * p[2] for p in points], marker="o", ms=3, label=label)
    for ax, title in zip(axes, ["render phase", "whole process"]):
        ax.set_xscale("log", base=2)
        ax.set_xlabel("threads")
        ax.set_title(f"predicted efficiency, {title}")
        ax.axhline(90, color="grey", lw=0.5, ls="--")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("efficiency %")
    axes[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "scaling.png", dpi=110)


def choices_command(args):
    default = {"render.tile_size": "16", "render.tile_order": '"scanline"', "render.partitioner": '"simple"'}
    configs = [("tile size", {**default, "render.tile_size": str(s)}) for s in args.tile_sizes]
    configs += [("order × partitioner", {**default, "render.tile_order": f'"{o}"', "render.partitioner": f'"{p}"'})
                for o in ORDERS for p in PARTITIONERS]
    results = {}
    for scene in args.scenes:
        for _ in range(args.repeats):
            for i, (_, c) in enumerate(configs):
                stats, _, _ = render(args, scene, 2, [f"{k}={v}" for k, v in c.items()])
                results.setdefault((scene, i), []).append(stats["seconds"]["render"])
        print(f"scaling: choices measured on {scene}", file=sys.stderr)
    lines = ["# Scheduling choices measured", "",
             f"Command: `{command_line()}`, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}.",
             f"Machine: {machine()}.", "",
             f"Render phase at 2 threads, median of {args.repeats} rounds (a round renders every setting once, in "
             "turn), as a ratio to the median of the defaults of the time (tile 16, scanline, simple) in the same "
             "rounds: below 1 is faster.", ""]
    header = "| setting | " + " | ".join(f"`{Path(s).stem}`" for s in args.scenes) + " | geometric mean |"
    lines += [header, "|---|" + "---:|" * (len(args.scenes) + 1)]
    base = {s: statistics.median(results[(s, configs.index(next(c for c in configs if c[1] == default)))])
            for s in args.scenes}
    for i, (kind, c) in enumerate(configs):
        name = (f"tile {c['render.tile_size']}" if kind == "tile size"
                else f"{c['render.tile_order'].strip(chr(34))}, {c['render.partitioner'].strip(chr(34))}")
        ratios = [statistics.median(results[(s, i)]) / base[s] for s in args.scenes]
        gm = 1.0
        for r in ratios:
            gm *= r
        gm **= 1 / len(ratios)
        lines.append(f"| {name} | " + " | ".join(f"{r:.3f}" for r in ratios) + f" | **{gm:.3f}** |")
    lines += ["", "Seconds (median) of the defaults: " +
              ", ".join(f"`{Path(s).stem}` {base[s]:.3f}" for s in args.scenes) + "."]
    (ROOT / "tools" / "reports" / "scheduling.md").write_text("\n".join(lines) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("command", choices=["predict", "choices"])
    parser.add_argument("--penumbra", default=str(ROOT / "build" / "penumbra"))
    parser.add_argument("--scenes", nargs="+", default=SCENES)
    parser.add_argument("--tile-sizes", type=lambda s: [int(x) for x in s.split(",")], default=None)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--set", action="append", default=[], help="a scene key override for every run")
    args = parser.parse_args()
    if args.tile_sizes is None:
        args.tile_sizes = [8, 16, 32] if args.command == "predict" else [8, 16, 32, 64]
    with open(LOCK, "w") as lock:
        print(f"scaling: waiting for {LOCK}", file=sys.stderr)
        fcntl.flock(lock, fcntl.LOCK_EX)
        (predict_command if args.command == "predict" else choices_command)(args)


if __name__ == "__main__":
    main()
