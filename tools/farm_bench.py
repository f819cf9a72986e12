#!/usr/bin/env python3
"""What farm rendering costs on this machine (tools/farm_bench.sh runs this in the tools venv):

1. Farm overhead: the whole tiled render through tools/farm.py (submit, render, merge) against
   one penumbra process with the same threads, interleaved, medians — against a running local
   cluster (--scheduler) and with farm.py starting its own (LocalCluster).
2. Merge time per megapixel: penumbra merge of tiles, and of spp parts, of a large frame.
3. Start-up cost per task: a tiny render as a Dask task (submit to result), the same render as a
   plain subprocess, and `penumbra --version`; on a private Slurm when one starts here, a trivial
   array task from submit to completion.

Writes the tables to tools/reports/farm.md (or --out). All figures of a table come from one run.
"""
import argparse
import json
import logging
import os
import platform
import resource
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))

from penumbra_farm.dask_farm import by_value, render_part  # noqa: E402

SCENE = os.path.join(ROOT, "scenes", "default.json")


def timed(argv, cpu=None, **kw):
    """Wall seconds of a process; its CPU seconds (user + system) are appended to `cpu`."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    p = subprocess.run(argv, capture_output=True, text=True, **kw)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(argv)} failed: {p.stderr[-2000:]}")
    if cpu is not None:
        cpu.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return wall


def median_and_range(xs):
    return statistics.median(xs), min(xs), max(xs)


def fmt(xs, scale=1.0, digits=3):
    m, lo, hi = median_and_range([x * scale for x in xs])
    return f"{m:.{digits}f} ({lo:.{digits}f}–{hi:.{digits}f})"


def overhead(a, tmp, client_address, report):
    render_args = ["--resolution", a.resolution, "--spp", str(a.spp), "--set", "output.preview=null"]
    single, farm_running, farm_local, phases = [], [], [], []
    farm = [sys.executable, os.path.join(ROOT, "tools", "farm.py"), SCENE, "--tiles", str(a.tiles),
            "--penumbra", a.penumbra]
    for r in range(a.repeats):
        single.append(timed([a.penumbra, SCENE, *render_args, "-q", "-t", str(a.threads), "-o",
                             os.path.join(tmp, "single.exr")]))
        out = os.path.join(tmp, f"running{r}.exr")
        farm_running.append(timed([*farm, "-o", out, "--scheduler", client_address, "--nthreads", "1", "--", *render_args]))
        with open(os.path.join(tmp, f"running{r}.farm", "summary.json")) as f:
            s = json.load(f)
        phases.append((s["seconds"]["render"], s["frames"][0]["merge_seconds"]))
        out = os.path.join(tmp, f"local{r}.exr")
        farm_local.append(timed([*farm, "-o", out, "--workers", str(a.threads), "--", *render_args]))
    base = statistics.median(single)
    report.append(f"""## Farm overhead: {a.tiles} tiles against one process

`penumbra scenes/default.json --resolution {a.resolution} --spp {a.spp} -t {a.threads}` against `tools/farm.py` rendering
the same image as {a.tiles} tiles on {a.threads} one-thread workers (`--nthreads 1`: the same {a.threads} threads) and
merging them; the three taking turns, {a.repeats} times; seconds, median (min–max). farm.py's time is all of it:
Python and Dask imports, connecting, `penumbra --check`, submitting, rendering, sending the tiles back, merging.

| run | seconds | against one process |
|---|---:|---:|
| one penumbra process, {a.threads} threads | {fmt(single)} | 1.00 |
| farm.py, running local cluster (`--scheduler`) | {fmt(farm_running)} | {statistics.median(farm_running) / base:.2f} |
| farm.py starting its own LocalCluster (`--workers {a.threads}`) | {fmt(farm_local)} | {statistics.median(farm_local) / base:.2f} |

Of farm.py's time against the running cluster, submit of the first tile to the last tile back: {fmt([p[0] for p in phases])} s
({statistics.median([p[0] for p in phases]) / base:.2f}× the single process); the merge: {fmt([p[1] for p in phases])} s.
""")


def merge_speed(a, tmp, report):
    width, height = (int(v) for v in a.merge_resolution.split("x"))
    megapixels = width * height / 1e6
    args = [SCENE, "-q", "-t", str(a.threads), "--resolution", a.merge_resolution, "--spp", "4",
            "--aovs", "depth,normal,albedo,samples,spp,error", "--set", "output.preview=null"]
    tiles = [os.path.join(tmp, f"m.t{i}.exr") for i in range(8)]
    for i, t in enumerate(tiles):
        timed([a.penumbra, *args, "--tile", f"{i}/8", "-o", t])
    splits = [os.path.join(tmp, f"m.s{k}.exr") for k in range(4)]
    for k, s in enumerate(splits):
        timed([a.penumbra, *args, "--spp-split", f"{k}/4", "-o", s])
    write = []
    for r in range(a.repeats + 2):  # the renderer writing the same frame, for scale
        timed([a.penumbra, *args, "--stats=" + os.path.join(tmp, "w.json"), "-o", os.path.join(tmp, "w.exr")])
        with open(os.path.join(tmp, "w.json")) as f:
            write.append(json.load(f)["seconds"]["write"])
    runs = {"tiles": ([], []), "splits": ([], [])}
    for r in range(a.repeats + 2):
        for name, inputs in (("tiles", tiles), ("splits", splits)):
            wall, cpu = runs[name]
            wall.append(timed([a.penumbra, "merge", "-q", "-t", str(a.threads), *inputs, "-o",
                               os.path.join(tmp, f"m.{name}.exr")], cpu))
    report.append(f"""## Merge time per megapixel

`penumbra merge -t {a.threads}` of a {a.merge_resolution} frame ({megapixels:.2f} MP) with every AOV (14 channels,
36 bytes per pixel, half beauty, zip): the whole process (start, read, check, assemble or average, write), {a.repeats + 2}
runs each, alternating; seconds per megapixel, median (min–max), as wall time and as CPU time (user + system,
which depends less on what else runs). Most of it is zip: decompressing the inputs and compressing the output.

| inputs | wall s per MP | CPU s per MP |
|---|---:|---:|
| 8 tiles (copied) | {fmt(runs["tiles"][0], 1 / megapixels, 3)} | {fmt(runs["tiles"][1], 1 / megapixels, 3)} |
| 4 spp parts of the whole frame (averaged: 4 × the pixels read) | {fmt(runs["splits"][0], 1 / megapixels, 3)} | {fmt(runs["splits"][1], 1 / megapixels, 3)} |
| for scale: the renderer writing the same frame (`--stats` seconds.write) | {fmt(write, 1 / megapixels, 3)} | |
""")


def startup(a, tmp, client, report):
    tiny = [SCENE, "--resolution", "16x12", "--spp", "1", "--set", "output.preview=null"]
    task = by_value(render_part)
    client.submit(task, tiny, a.penumbra, 1, pure=False).result()  # warm: the function is sent once
    as_task, as_process, version = [], [], []
    for _ in range(a.tasks):
        start = time.perf_counter()
        result = client.submit(task, tiny, a.penumbra, 1, pure=False).result()
        as_task.append(time.perf_counter() - start)
        assert result["status"] == 0, result
        as_process.append(timed([a.penumbra, *tiny, "-q", "-t", "1", "-o", os.path.join(tmp, "tiny.exr")]))
        version.append(timed([a.penumbra, "--version"]))
    rows = [f"| `penumbra --version` (a plain subprocess) | {fmt(version, 1000, 1)} |",
            f"| the tiny render, a plain subprocess | {fmt(as_process, 1000, 1)} |",
            f"| the tiny render as a Dask task (submit → result, the EXR sent back) | {fmt(as_task, 1000, 1)} |"]
    slurm = slurm_latency(a, tmp)
    if slurm:
        rows.append(f"| a trivial Slurm array task, submit → COMPLETED (private single-node Slurm) | {fmt(slurm, 1000, 0)} |")
    report.append(f"""## Start-up cost per task

A tiny render (`--resolution 16x12 --spp 1`, one thread) {a.tasks} times, taking turns; milliseconds, median (min–max).
The Dask task runs on one of the running local cluster's workers and includes the task's round trip
and its temporary folder.

| what | ms |
|---|---:|
{chr(10).join(rows)}
""")


def slurm_latency(a, tmp):
    from penumbra_farm.local_slurm import LocalSlurm, Unavailable
    cluster = LocalSlurm(os.path.join(tmp, "slurm"))
    try:
        cluster.up()
    except Unavailable as e:
        print(f"farm_bench: no Slurm figures: {e}", file=sys.stderr)
        return None
    try:
        times = []
        for _ in range(a.slurm_tasks):
            start = time.perf_counter()
            job = subprocess.run(["sbatch", "--parsable", "--array=0-0", "-o", "/dev/null", f"--chdir={tmp}", "--wrap",
                                  f"{a.penumbra} --version"], capture_output=True, text=True,
                                 env=cluster.env()).stdout.strip()
            while True:
                state = subprocess.run(["scontrol", "show", "job", "-o", job], capture_output=True, text=True,
                                       env=cluster.env()).stdout
                if "JobState=COMPLETED" in state:
                    break
                if "JobState=FAILED" in state or time.perf_counter() - start > 60:
                    raise RuntimeError(f"slurm job {job}: {state}")
                time.sleep(0.02)
            times.append(time.perf_counter() - start)
        return times
    finally:
        cluster.down()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--penumbra", default=os.path.join(ROOT, "build", "penumbra"))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--tiles", type=int, default=8)
    ap.add_argument("--resolution", default="640x480")
    ap.add_argument("--spp", type=int, default=16)
    ap.add_argument("--merge-resolution", default="1920x1080")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--tasks", type=int, default=20)
    ap.add_argument("--slurm-tasks", type=int, default=5)
    ap.add_argument("--command", default="tools/farm_bench.sh")
    ap.add_argument("--out", default=os.path.join(ROOT, "tools", "reports", "farm.md"))
    a = ap.parse_args()
    a.penumbra = os.path.abspath(a.penumbra)

    import dask
    import distributed
    from distributed import Client, LocalCluster

    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    report = [f"""# Farm rendering: overhead, merge speed, start-up per task

Made by `{a.command}` at commit {commit}, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, on {platform.processor() or platform.machine()},
{os.cpu_count()} logical CPUs, Linux {platform.release()}, Dask distributed {distributed.__version__}; load average
{' '.join(f'{x:.2f}' for x in os.getloadavg())} at the start (other work shares these cores: compare figures within a table only).
"""]
    with tempfile.TemporaryDirectory(prefix="farm-bench-") as tmp:
        with dask.config.set({"temporary-directory": tmp}):
            cluster = LocalCluster(n_workers=a.threads, threads_per_worker=1, processes=True, host="127.0.0.1",
                                   dashboard_address="127.0.0.1:0", local_directory=tmp, silence_logs=logging.ERROR)
            client = Client(cluster)
            try:
                overhead(a, tmp, cluster.scheduler_address, report)
                merge_speed(a, tmp, report)
                startup(a, tmp, client, report)
            finally:
                client.close()
                cluster.close()
    report[0] += f"Load average at the end: {' '.join(f'{x:.2f}' for x in os.getloadavg())}.\n"
    os.makedirs(os.path.dirname(a.out), exist_ok=True)
    with open(a.out, "w") as f:
        f.write("\n".join(report))
    print("\n".join(report))


if __name__ == "__main__":
    main()
