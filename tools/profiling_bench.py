#!/usr/bin/env python3
"""What profiling costs while rendering: the render phase with the tracer's work counters compiled
in (the normal build) against compiled out, and with --trace against without.

    tools/profiling_bench.py [--rounds 7] [--baseline BINARY] [--trace-only] [--scenes S...] [--set KEY=VALUE ...]
    tools/profiling_bench.py --instructions [--scenes S...]

Builds build-nocounters/ (Release, -DPENUMBRA_WORK_COUNTERS=OFF) beside build/, then renders each
scene on 2 threads in rounds; a round runs every variant once, in turn, so a change of the
machine's load hits all of them. Variants: `counters` (build/penumbra, the default), `no
counters` (build-nocounters/penumbra), `counters + --trace` (the per-tile records are kept in
every variant, the stats need them; --trace writes them out after the render, which the
process's wall time shows), and with --baseline a binary to compare against (e.g. one built from
the commit before the tile scheduler). Reports medians of the render phase and of the process's
wall time, and each variant's median ratio to `no counters` over the rounds, to
tools/reports/profiling_overhead.md. --trace-only leaves out `no counters` (no second build; the
ratios are then to `counters`). Holds /tmp/penumbra-measure.lock while timing.

--instructions counts instructions instead of timing (valgrind's callgrind, 1 thread, 160×120):
noise-free on a loaded machine. Each variant renders at 1 and at 9 spp; (Ir@9 − Ir@1)/8 is the
render's instructions per sample per pixel, where the counters' cost shows, and Ir@9 the whole
process's, where --trace's (written after the render) shows. Writes
tools/reports/profiling_instructions.md.
"""
import argparse
import fcntl
import json
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SCENES = ["scenes/default.json", "scenes/cones.json", "scenes/specular.json", "scenes/large.json"]


def build_without_counters():
    folder = ROOT / "build-nocounters"
    if not (folder / "build.ninja").exists():
        subprocess.run(["cmake", "-S", ROOT, "-B", folder, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                        "-DPENUMBRA_WORK_COUNTERS=OFF"], check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", folder, "--target", "penumbra", "--", "-j2"], check=True, stdout=subprocess.DEVNULL)
    return str(folder / "penumbra")


def run(binary, scene, extra, overrides):
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [binary, scene, "-q", "-t", "2", "-o", f"{tmp}/o.exr", f"--stats={tmp}/s.json", "--set", "output.preview=null"]
        for o in overrides:
            cmd += ["--set", o]
        cmd += [a.replace("TMP", tmp) for a in extra]
        cpu = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        subprocess.run(cmd, check=True, cwd=ROOT)
        wall = time.perf_counter() - start
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = after.ru_utime + after.ru_stime - cpu.ru_utime - cpu.ru_stime
        return json.loads(Path(f"{tmp}/s.json").read_text())["seconds"]["render"], wall, cpu


def instructions(binary, scene, extra, spp):
    """Instructions the whole process executes (callgrind), 1 thread, 160×120 at `spp`."""
    with tempfile.TemporaryDirectory() as tmp:
        cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={tmp}/cg.out", binary, scene, "-q", "-t", "1",
               "-o", f"{tmp}/o.exr", "--set", "output.preview=null", "--set", "film.width=160", "--set",
               "film.height=120", "--set", f"render.spp={spp}"] + [a.replace("TMP", tmp) for a in extra]
        subprocess.run(cmd, check=True, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for line in Path(f"{tmp}/cg.out").read_text().splitlines():
            if line.startswith("summary:"):
                return int(line.split()[1])
    raise RuntimeError("callgrind wrote no summary")


def instructions_report(args, variants):
    lines = ["# What profiling costs, in instructions", "",
             f"Command: `tools/profiling_bench.py {' '.join(sys.argv[1:])}`, "
             f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; valgrind callgrind, 1 thread, 160×120.", "",
             "per spp: (Ir at 9 spp − Ir at 1 spp)/8, the render's instructions per sample per pixel; process: Ir of "
             "the whole 9-spp process. Ratios to `no counters` (the -DPENUMBRA_WORK_COUNTERS=OFF build).", "",
             "| scene | variant | per spp Ir | ratio | process Ir | ratio |", "|---|---|---:|---:|---:|---:|"]
    for scene in args.scenes:
        counts = {name: (instructions(b, scene, e, 1), instructions(b, scene, e, 9)) for name, b, e in variants}
        base_one, base_nine = counts[variants[0][0]]
        for name, (one, nine) in counts.items():
            lines.append(f"| `{Path(scene).stem}` | {name} | {(nine - one) / 8:,.0f} | "
                         f"{(nine - one) / (base_nine - base_one):.4f} | {nine:,} | {nine / base_nine:.4f} |")
        print(f"profiling_bench: {scene} done", file=sys.stderr)
    out = ROOT / "tools" / "reports" / "profiling_instructions.md"
    out.write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--baseline")
    parser.add_argument("--scenes", nargs="+", default=SCENES)
    parser.add_argument("--set", action="append", default=[])
    parser.add_argument("--trace-only", action="store_true")
    parser.add_argument("--instructions", action="store_true")
    args = parser.parse_args()
    variants = [] if args.trace_only else [("no counters", build_without_counters(), [])]
    variants += [("counters", str(ROOT / "build" / "penumbra"), []),
                 ("counters + --trace", str(ROOT / "build" / "penumbra"), ["--trace", "TMP/t.json"])]
    if args.instructions:
        instructions_report(args, variants)
        return
    reference = variants[0][0]
    if args.baseline:
        variants.append(("baseline", args.baseline, []))
    results = {}
    with open("/tmp/penumbra-measure.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        load = " ".join(Path("/proc/loadavg").read_text().split()[:3])
        for scene in args.scenes:
            for _ in range(args.rounds):
                for name, binary, extra in variants:
                    results.setdefault((scene, name), []).append(run(binary, scene, extra, args.set))
            print(f"profiling_bench: {scene} done", file=sys.stderr)
    lines = ["# What profiling costs while rendering", "",
             f"Command: `tools/profiling_bench.py {' '.join(sys.argv[1:])}`, "
             f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; 2 threads, {args.rounds} rounds (each runs every "
             f"variant once, in turn); load average before: {load}.", "",
             "Render phase (`seconds.render`) and process wall time, medians; ratio: median over the rounds of the "
             f"variant's render time (process wall time, process CPU time) over `{reference}`' in the same round. On a "
             "loaded machine the CPU time (user + system, all threads) varies least: waiting for a core is not in it.", "",
             f"| scene | variant | render s | process s | render ratio to {reference} | process ratio | CPU ratio |",
             "|---|---|---:|---:|---:|---:|---:|"]
    for scene in args.scenes:
        base = results[(scene, reference)]
        for name, _, _ in variants:
            r = results[(scene, name)]
            ratio = statistics.median(a[0] / b[0] for a, b in zip(r, base))
            wall_ratio = statistics.median(a[1] / b[1] for a, b in zip(r, base))
            cpu_ratio = statistics.median(a[2] / b[2] for a, b in zip(r, base))
            lines.append(f"| `{Path(scene).stem}` | {name} | {statistics.median(x[0] for x in r):.3f} | "
                         f"{statistics.median(x[1] for x in r):.3f} | {ratio:.4f} | {wall_ratio:.4f} | {cpu_ratio:.4f} |")
    out = ROOT / "tools" / "reports" / "profiling_overhead.md"
    out.write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
