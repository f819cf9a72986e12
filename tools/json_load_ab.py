#!/usr/bin/env python3
"""Interleaved A/B of plain-JSON load times: Penumbra builds against each other and against
Python's json.load of the same file, in the same rounds (issue 10's "≥ 5× json.load").

    tools/json_load_ab.py ROUNDS SCENE NAME=PENUMBRA_BINARY... [--python]

Each round runs every binary once (`BINARY SCENE --check --stats -q -t 2`, its seconds.load) and,
with --python, `python -c json.load` (the .venv-tools interpreter if there is one, else python3).
Prints each round, the medians, and per binary the median over rounds of python/ours: a ratio
measured within one round, which a loaded machine's swings affect less than a ratio of medians.
"""
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    rounds, scene = int(sys.argv[1]), sys.argv[2]
    binaries = [a.split("=", 1) for a in sys.argv[3:] if "=" in a]
    with_python = "--python" in sys.argv[3:]
    venv = ROOT / ".venv-tools" / "bin" / "python"
    python = str(venv) if venv.exists() else "python3"
    seconds = {name: [] for name, _ in binaries}
    if with_python:
        seconds["python"] = []
    code = "import json,sys,time; t=time.perf_counter(); json.load(open(sys.argv[1])); print(time.perf_counter()-t)"
    for r in range(rounds):
        for name, binary in binaries:
            out = subprocess.run([binary, scene, "--check", "--stats", "-q", "-t", "2"], capture_output=True, text=True)
            if out.returncode:
                sys.exit(out.stderr)
            stats = json.loads(out.stdout)
            seconds[name].append((stats[0] if isinstance(stats, list) else stats)["seconds"]["load"])
        if with_python:
            seconds["python"].append(float(subprocess.run([python, "-c", code, scene], capture_output=True, text=True,
                                                          check=True).stdout))
        print(f"round {r + 1}:", {k: round(v[-1], 3) for k, v in seconds.items()}, flush=True)
    for name, values in seconds.items():
        print(f"{name}: median {statistics.median(values):.3f} s of", [round(v, 3) for v in values])
    if with_python:
        for name, _ in binaries:
            ratios = [p / o for p, o in zip(seconds["python"], seconds[name])]
            print(f"{name}: python/ours per round, median {statistics.median(ratios):.2f}x")


if __name__ == "__main__":
    main()
