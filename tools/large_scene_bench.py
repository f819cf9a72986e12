#!/usr/bin/env python3
"""Large scenes: load, BVH build, memory and ray throughput against scene size (issue 10).

    tools/large_scene_bench.sh [--sizes S M L XL XL-I cones-L] [--runs 3] [--data DIR] [--report FILE]

For each size (tools/generate_scene.py writes the scenes into DIR once; default
/tmp/penumbra-large-scenes) and each form (one JSON object per primitive, and the bulk .npy
sets), runs `penumbra SCENE --stats -q -t 2` at 320x180, 1 spp, `--runs` times, interleaved
with the other forms, and takes medians of: load seconds, BVH build seconds, peak resident
memory, Embree's bytes and the geometry's own bytes per primitive, render Mrays/s. For the JSON
form of L and cones-L it also times Python's json.load of the same file in the same rounds.
A second table orders the bulk forms by primitives seen: build seconds, bytes per primitive and
Mrays/s as the scene grows (the README's scaling table). Then tools/bench/integrator
(integrator_bench) on the bulk L and XL scenes: the integrator's
Mrays/s against bare Embree tracing the same ray workload on the same Embree scene, 2 threads.
Writes the tables, the machine and the commands to --report (tools/reports/large_scenes.md).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def run_penumbra(binary, scene, extra):
    cmd = [str(binary), str(scene), "-q", "-t", "2", "--resolution", "320x180", "--spp", "1", "--stats",
           "-o", "/tmp/penumbra-large-bench.exr", "--set", "output.preview=null"] + extra
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def python_load_seconds(path):
    code = "import json,sys,time; t=time.perf_counter(); json.load(open(sys.argv[1])); print(time.perf_counter()-t)"
    return float(subprocess.run([sys.executable, "-c", code, str(path)], check=True, capture_output=True, text=True).stdout)


def primitives(stats):
    size = stats["scene_size"]
    direct = sum(v for k, v in size.items() if k not in ("lights", "instances", "instanced_primitives", "light_quads")
                 and not k.startswith("prototype_"))
    stored = direct + sum(v for k, v in size.items() if k.startswith("prototype_"))
    return direct + size.get("instanced_primitives", 0), stored


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", nargs="+", default=["S", "M", "L", "XL", "XL-I", "cones-L"])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--data", default="/tmp/penumbra-large-scenes")
    parser.add_argument("--penumbra", default=str(ROOT / "build" / "penumbra"))
    parser.add_argument("--integrator-bench", default=str(ROOT / "build" / "integrator_bench"))
    parser.add_argument("--integrator-sizes", nargs="*", default=["L", "XL"])
    parser.add_argument("--report", default=str(ROOT / "tools" / "reports" / "large_scenes.md"))
    args = parser.parse_args()
    data = Path(args.data)
    scenes = []  # (size, form, path)
    for size in args.sizes:
        forms = ["bulk"] if size == "XL-I" else ["json", "bulk"]
        paths = {form: data / f"{size}-{form}.json" for form in forms}
        if not all(p.exists() for p in paths.values()):
            print(f"generating {size} in {data} ...", file=sys.stderr)
            subprocess.run([sys.executable, str(ROOT / "tools" / "generate_scene.py"), size, str(data)], check=True,
                           stdout=subprocess.DEVNULL)
        scenes += [(size, form, paths[form]) for form in forms]

    results = {key[:2]: [] for key in scenes}
    python = {}
    for r in range(args.runs):
        for size, form, path in scenes:
            print(f"run {r + 1}/{args.runs}: {size} {form}", file=sys.stderr)
            results[(size, form)].append(run_penumbra(args.penumbra, path, []))
            if form == "json" and size in ("L", "cones-L"):
                python.setdefault(size, []).append(python_load_seconds(path))

    med = statistics.median
    lines = []
    lines.append("| scene | form | primitives seen | stored | file MB | load s | build s | peak MiB | Embree B/prim | records B/prim | Mrays/s |")
    lines.append("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for size, form, path in scenes:
        runs = results[(size, form)]
        seen, stored = primitives(runs[0])
        file_mb = path.stat().st_size / 1e6
        if form == "bulk":
            columns = data / f"{size}-columns"
            file_mb += sum(f.stat().st_size for f in columns.glob("*.npy")) / 1e6
        mesh = data / f"{size}-terrain.obj"
        if mesh.exists():
            file_mb += mesh.stat().st_size / 1e6
        lines.append("| {} | {} | {:,} | {:,} | {:.0f} | {:.3f} | {:.3f} | {:.0f} | {:.0f} | {:.0f} | {:.2f} |".format(
            size, form, seen, stored, file_mb,
            med(s["seconds"]["load"] for s in runs), med(s["seconds"]["build"] for s in runs),
            med(s["memory_bytes"]["peak_resident"] for s in runs) / 2**20,
            med(s["memory_bytes"]["embree"] for s in runs) / stored,
            med(s["memory_bytes"]["geometry"] for s in runs) / stored,
            med(s["mrays_per_second"] for s in runs)))
    table = "\n".join(lines)
    # How build time, memory and speed go with size: the bulk forms (the JSON forms build the
    # same Embree scenes), by primitives seen — the README's scaling table.
    scaling = ["| primitives seen | scene | build s | bytes/primitive (Embree + records) | Mrays/s |", "|---:|---|---:|---:|---:|"]
    for size, form, path in sorted((k for k in scenes if k[1] == "bulk"), key=lambda k: primitives(results[k[:2]][0])[0]):
        runs = results[(size, form)]
        seen, stored = primitives(runs[0])
        embree = med(s["memory_bytes"]["embree"] for s in runs) / stored
        records = med(s["memory_bytes"]["geometry"] for s in runs) / stored
        scaling.append(f"| {seen:,} | {size} | {med(s['seconds']['build'] for s in runs):.3f} | "
                       f"{embree + records:.0f} ({embree:.0f} + {records:.0f}) | {med(s['mrays_per_second'] for s in runs):.2f} |")
    scaling_table = "\n".join(scaling)
    json_lines = ["| scene | Penumbra load s (median) | Python json.load s (median) | ratio |", "|---|---:|---:|---:|"]
    for size, times in python.items():
        ours = med(s["seconds"]["load"] for s in results[(size, "json")])
        json_lines.append(f"| {size} | {ours:.3f} | {med(times):.3f} | {med(times) / ours:.1f}× |")
    json_table = "\n".join(json_lines)

    integrator = ""
    bench_scenes = [str(data / f"{size}-bulk.json") for size in args.integrator_sizes if (size, "bulk") in results]
    if bench_scenes and Path(args.integrator_bench).exists():
        print("integrator_bench ...", file=sys.stderr)
        integrator = subprocess.run([args.integrator_bench, "--resolution", "320x180", "--spp", "4", "--runs",
                                     str(args.runs)] + bench_scenes, check=True, capture_output=True, text=True).stdout

    machine = subprocess.run(["sh", "-c", "grep -m1 'model name' /proc/cpuinfo | cut -d: -f2; nproc; uname -r"],
                             capture_output=True, text=True).stdout.split("\n")
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    report = f"""# Large scenes: load, build, memory and speed against size

Made by `tools/large_scene_bench.sh {' '.join(sys.argv[1:])}` at commit {commit}, {time.strftime('%Y-%m-%d %H:%M', time.gmtime())} UTC,
on{machine[0]}, {machine[1].strip()} logical CPUs, Linux {machine[2].strip()}, Release build, 2 threads; load
average at the end {open('/proc/loadavg').read().split()[:3]} (a shared machine: compare rows of one run, not runs).
Scenes from `tools/generate_scene.py` (a forest of analytic trees — cylinder, two cones, sphere,
disk — on a triangle terrain; XL-I: the M forest as a prototype placed 10⁴ times; cones-L: 10⁶
cones and a floor). Each figure is the median of {args.runs} interleaved runs of
`penumbra SCENE --stats -q -t 2 --resolution 320x180 --spp 1`. "primitives seen" counts what
the camera can hit (instanced ones once per instance); "stored" what is kept in memory. Bytes per
primitive are over stored primitives: Embree's (BVH; mesh buffers are shared, so not in it) and
the geometry's own records. "file MB" includes the .npy columns and the terrain OBJ. Load time
includes reading the terrain OBJ.

{table}

## Primitives → build, memory, speed (bulk forms; bytes per stored primitive)

{scaling_table}

## Plain JSON against Python's json.load (same file, same rounds)

{json_table}

## The integrator against bare Embree on the same Embree scene (integrator_bench, 320x180, 4 spp)

{integrator}
"""
    Path(args.report).write_text(report)
    print(report)


if __name__ == "__main__":
    main()
