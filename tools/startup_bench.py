#!/usr/bin/env python3
"""Start-up cost of penumbra binaries: `--version` and a tiny render, wall time and peak RSS.

    startup_bench.py --label NAME=BINARY [--label NAME=BINARY ...] [--runs 20] [--out REPORT.md]

For each binary: the number of shared libraries it loads (`ldd BINARY | wc -l`, counted as the
issue counts them), `BINARY --version`, and a 16x12, 1 spp render of scenes/default.json with
its EXR and PNG preview written to a temporary folder. Then, to tell which library costs what,
an empty C++ program linked (with --no-as-needed) against nothing, OpenColorIO alone, the image
module's libraries, and OpenImageIO. Every measurement is one process; binaries take turns run
by run, so drift on a busy machine hits them alike, and one untimed run of each first warms the
page cache. Reported: medians over --runs runs (and the minimum of the wall times).
"""
import argparse
import datetime
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

# Empty programs and the libraries each links: what loading those libraries alone costs.
PROBES = [
    ("no library", []),
    ("OpenColorIO", ["-lOpenColorIO"]),
    ("image module: OpenEXR, OpenColorIO, libpng, libjpeg", ["-lOpenEXR-3_1", "-lOpenColorIO", "-lpng16", "-ljpeg"]),
    ("OpenImageIO", ["-lOpenImageIO"]),
]


def run_once(argv, cwd, rss_file):
    """Wall seconds and peak RSS (MiB) of one run of argv; raises if it fails.

    The RSS comes from GNU time, not from wait4 here: a child forked from this Python process
    starts with Python's resident pages, and ru_maxrss keeps that high-water mark across exec.
    GNU time forks from its own 1 MiB. Its fork and exec add about a millisecond to the wall
    time, the same for every binary.
    """
    start = time.perf_counter()
    done = subprocess.run(["/usr/bin/time", "-f", "%M", "-o", rss_file] + argv, cwd=cwd,
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(argv)} failed ({done.returncode}): {done.stderr}")
    with open(rss_file) as f:
        return wall, int(f.read().split()[-1]) / 1024.0  # GNU time reports KiB


def library_count(binary):
    out = subprocess.run(["ldd", binary], check=True, capture_output=True, text=True).stdout
    return len(out.splitlines())


def build_probes(folder):
    source = os.path.join(folder, "probe.cpp")
    with open(source, "w") as f:
        f.write("#include <cstdio>\nint main() { std::puts(\"probe\"); }\n")
    probes = []
    for i, (name, libs) in enumerate(PROBES):
        binary = os.path.join(folder, f"probe{i}")
        subprocess.run(["g++", "-O2", source, "-o", binary, "-Wl,--no-as-needed"] + libs, check=True)
        probes.append((name, binary))
    return probes


def cpu_model():
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    return platform.processor() or "unknown CPU"


def measure(jobs, runs, cwd, tmp):
    """jobs: {key: argv}. Returns {key: [(wall, rss), ...]}, the jobs taking turns."""
    samples = {key: [] for key in jobs}
    for run in range(runs + 1):
        for key, argv in jobs.items():
            result = run_once(argv, cwd, os.path.join(tmp, "rss"))
            if run > 0:  # run 0 warms the page cache
                samples[key].append(result)
    return samples


def cells(results):
    walls = [w for w, _ in results]
    rss = [r for _, r in results]
    return [f"{1000 * statistics.median(walls):.1f} ({1000 * min(walls):.1f})", f"{statistics.median(rss):.1f}"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--label", action="append", required=True, metavar="NAME=BINARY")
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--root", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap.add_argument("--commit", default="unknown")
    ap.add_argument("--command", default=" ".join(sys.argv))
    ap.add_argument("--out")
    args = ap.parse_args()
    binaries = [tuple(item.split("=", 1)) for item in args.label]

    with tempfile.TemporaryDirectory() as tmp:
        probes = build_probes(tmp)
        jobs = {}
        for tag, (name, binary) in enumerate(binaries):
            jobs[(name, "version")] = [binary, "--version"]
            jobs[(name, "render")] = [binary, "scenes/default.json", "-q", "--resolution", "16x12", "--spp", "1",
                                      "-o", f"{tmp}/{tag}.exr", "--preview", f"{tmp}/{tag}.png"]
        for name, binary in probes:
            jobs[(name, "probe")] = [binary]
        samples = measure(jobs, args.runs, args.root, tmp)
        probe_libraries = {name: library_count(binary) for name, binary in probes}

    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    load = " ".join(f"{x:.2f}" for x in os.getloadavg())
    lines = [
        "# Start-up cost: `penumbra --version` and a tiny render",
        "",
        f"Made by `{args.command}` at commit {args.commit}, {now}, on {cpu_model()}, "
        f"{os.cpu_count()} logical CPUs, {platform.system()} {platform.release()} "
        f"(load average {load} at the end; wall times are noisier on a busy machine). Binaries:",
        "",
    ]
    lines += [f"- **{name}**: `{binary}`" for name, binary in binaries]
    lines += [
        "",
        f"Medians of {args.runs} runs each, all programs taking turns: wall time from start to exit in ms "
        "(minimum in brackets), peak RSS in MiB (maximum resident set size, `/usr/bin/time -f %M`). "
        "Tiny render: `penumbra scenes/default.json -q --resolution 16x12 --spp 1 -o T.exr --preview T.png`, "
        "all threads. Libraries: `ldd BINARY | wc -l`.",
        "",
        "| binary | libraries | `--version` ms | `--version` MiB | tiny render ms | tiny render MiB |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for name, binary in binaries:
        row = [name, str(library_count(binary))] + cells(samples[(name, "version")]) + cells(samples[(name, "render")])
        lines.append("| " + " | ".join(row) + " |")
    lines += [
        "",
        "What loading a library set alone costs: an empty C++ program (`puts`) linked with "
        "`-Wl,--no-as-needed` against it, same runs.",
        "",
        "| empty program linked against | libraries | start ms | MiB |",
        "|---|---:|---:|---:|",
    ]
    for name, _ in probes:
        lines.append("| " + " | ".join([name, str(probe_libraries[name])] + cells(samples[(name, "probe")])) + " |")
    text = "\n".join(lines) + "\n"
    print(text, end="")
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
