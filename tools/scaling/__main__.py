#!/usr/bin/env python3
"""Thread scaling past this machine, and the scheduling choices measured on it.

    python3 tools/scaling predict [--scenes S...] [--tile-sizes 8,16,32] [--repeats 3] [--set KEY=VALUE ...]
    python3 tools/scaling choices [--scenes S...] [--repeats 3] [--set KEY=VALUE ...]

`predict` renders each scene at each tile size on 1 and on 2 threads (--trace, --stats; the
runs interleaved, 1 and 2 taking turns, so a change in the machine's load hits both), replays
the 1-thread trace's per-tile costs through the scheduler model (model.py: greedy dynamic
assignment in the order the tiles ran, plus the phases outside the tiles — load, build, write —
each by Amdahl's law with the serial fraction its own 1- and 2-thread medians give), checks its
2-thread prediction against the 2-thread measurement (medians), and predicts the speed-up and
efficiency of the render phase and of the whole process at 4 … 256 threads, with the tail and
the phase that limit them. It writes tools/reports/scaling.md (the tables and the command) and
tools/reports/scaling.png (the plot, drawn by plot.py in the shared .venv-tools, where
tools/venv.sh installs matplotlib).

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


PHASES = ["load", "build", "write"]


def phases_of(one, two):
    """The phases outside the tiles, each with its median seconds at 1 thread and the serial
    fraction that its 1- and 2-thread medians give."""
    out = []
    for name in PHASES:
        t1 = statistics.median(r[0]["seconds"][name] for r in one)
        t2 = statistics.median(r[0]["seconds"][name] for r in two)
        out.append(model.Phase(name, t1, model.serial_fraction(t1, t2)))
    return out


def limiting_phase(phases, render_seconds, threads):
    """What takes the largest share of the predicted process time at `threads`: a phase or the tiles."""
    parts = {p.name: p.at(threads) for p in phases}
    parts["render"] = render_seconds
    name = max(parts, key=parts.get)
    return name, parts[name] / sum(parts.values())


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
    rows, validation, phase_rows, plot = [], [], [], {}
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
            phases = phases_of(one, two)
            p2 = model.predict(costs, 2, phases, order, t1)
            validation.append((scene, size, len(costs), t1, t2, p2.render, p2.render / t2 - 1, t1 / t2, wall1 / wall2))
            phase_rows.append((scene, size, phases))
            for threads in THREADS:
                p = model.predict(costs, threads, phases, order, t1)
                lpt = model.predict(costs, threads, phases, model.largest_first(costs), t1)
                rows.append((scene, size, threads, len(costs) / threads, p, lpt, limiting_phase(phases, p.render, threads)))
                plot.setdefault(f"{Path(scene).stem}, tile {size}", []).append(
                    (threads, p.efficiency_render, p.efficiency_total))
            print(f"scaling: {scene} tile {size}: 1 thread {t1:.3f} s, 2 threads {t2:.3f} s (x{t1 / t2:.3f}), "
                  f"predicted {p2.render:.3f} s ({100 * (p2.render / t2 - 1):+.1f} %)", file=sys.stderr)
    write_scaling_report(args, rows, validation, phase_rows, plot)


def write_scaling_report(args, rows, validation, phase_rows, plot):
    out = ROOT / "tools" / "reports"
    lines = ["# Thread scaling: measured at 1 and 2 threads, predicted beyond", "",
             f"Command: `{command_line()}`, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}.",
             f"Machine: {machine()}.", "",
             "Per-tile costs come from the 1-thread `--trace` (the run with the median render time of "
             f"{args.repeats}); the model (tools/scaling/model.py) replays them in the order they ran with greedy "
             "dynamic assignment and adds the phases outside the tiles (load, build, write) by Amdahl's law, each "
             "with the serial fraction s = 2·t₂/t₁ − 1 of its own 1- and 2-thread medians (clamped to [0, 1]).", "",
             "## Validation at 2 threads (render phase, medians)", "",
             "| scene | tile | tiles | 1 thread s | 2 threads s | predicted 2 s | error | 1→2 render | 1→2 process |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for scene, size, tiles, t1, t2, p2, err, sp, spw in validation:
        lines.append(f"| `{scene}` | {size} | {tiles} | {t1:.3f} | {t2:.3f} | {p2:.3f} | {100 * err:+.1f} % | "
                     f"{sp:.3f}× | {spw:.3f}× |")
    lines += ["", "## The phases outside the tiles (medians; s: Amdahl's serial fraction)", "",
              "| scene | tile | " + " | ".join(f"{n} 1 thread s | {n} 2 threads s | {n} s" for n in PHASES) + " |",
              "|---|---:|" + "---:|" * (3 * len(PHASES))]
    for scene, size, phases in phase_rows:
        lines.append(f"| `{scene}` | {size} | " +
                     " | ".join(f"{p.one:.3f} | {p.at(2):.3f} | {p.serial:.2f}" for p in phases) + " |")
    lines += ["", "## Predicted efficiency (speed-up / threads)", "",
              "render: the render phase in the measured tile order; LPT: the same tiles largest first (an oracle "
              "for `tile_order: cost`); process: with the phases outside the tiles; tail: from the first idle "
              "thread to the end, as a share of the predicted render time; limit: the part with the largest "
              "share of the predicted process time.", "",
              "| scene | tile | threads | tiles/thread | render | LPT | process | tail | limit |",
              "|---|---:|---:|---:|---:|---:|---:|---:|---|"]
    for scene, size, threads, per, p, lpt, (limit, share) in rows:
        if threads < 4:
            continue
        lines.append(f"| `{scene}` | {size} | {threads} | {per:.1f} | {100 * p.efficiency_render:.1f} % | "
                     f"{100 * lpt.efficiency_render:.1f} % | {100 * p.efficiency_total:.1f} % | "
                     f"{100 * p.tail / p.render:.1f} % | {limit} {100 * share:.0f} % |")
    (out / "scaling.md").write_text("\n".join(lines) + "\n")
    draw_plot(plot, out / "scaling.png")


def draw_plot(plot, path):
    """The plot, drawn by plot.py with the shared .venv-tools' matplotlib (tools/venv.sh)."""
    tools = ROOT / "tools"
    setup = subprocess.run(["bash", "-c", f'source "{tools}/venv.sh" && tools_venv matplotlib matplotlib'])
    python = ROOT / ".venv-tools" / "bin" / "python"
    if setup.returncode != 0 or not python.exists():
        print("scaling: matplotlib could not be set up in .venv-tools, no plot", file=sys.stderr)
        return
    subprocess.run([str(python), str(Path(__file__).resolve().parent / "plot.py"), str(path)],
                   input=json.dumps(plot), text=True, check=True)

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
