#!/usr/bin/env python3
"""How long Penumbra takes to stop after SIGINT: from the signal to the process's exit, with the
partial EXR and the checkpoint written.

    tools/interrupt_latency.py [--runs 10] [--penumbra build/penumbra] [SCENE] [-- PENUMBRA_ARGS...]

Renders SCENE (default scenes/specular.json at 640x480, 256 spp: a long render) and sends SIGINT
after a random 0.5–2 s, `--runs` times; prints each run's latency and exit status, then the
median and the maximum, and checks each EXR says it is partial (with numpy and OpenEXR, when
they import).
"""
import argparse
import random
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--penumbra", default=str(ROOT / "build" / "penumbra"))
    parser.add_argument("scene", nargs="?", default="scenes/specular.json")
    parser.add_argument("extra", nargs="*")
    args = parser.parse_args()
    try:
        import OpenEXR
    except ImportError:
        OpenEXR = None
    rng = random.Random(1)
    latencies = []
    for run in range(args.runs):
        with tempfile.TemporaryDirectory() as tmp:
            cmd = [args.penumbra, args.scene, "-q", "-o", f"{tmp}/out.exr", "--spp", "256", "--set", "output.preview=null"]
            child = subprocess.Popen(cmd + args.extra, cwd=ROOT)
            time.sleep(rng.uniform(0.5, 2.0))
            sent = time.perf_counter()
            child.send_signal(signal.SIGINT)
            status = child.wait()
            latency = time.perf_counter() - sent
            latencies.append(latency)
            partial = "?"
            if OpenEXR and Path(f"{tmp}/out.exr").exists():
                header = OpenEXR.File(f"{tmp}/out.exr").header()
                partial = f"partial={header.get('penumbra:partial')} {header.get('penumbra:tilesDoneCount')}/{header.get('penumbra:tilesTotal')} tiles"
            checkpoint = Path(f"{tmp}/out.exr.checkpoint").exists()
            print(f"run {run}: exit {status} after {latency:.3f} s, {partial}, checkpoint {checkpoint}")
    print(f"SIGINT to exit: median {statistics.median(latencies):.3f} s, max {max(latencies):.3f} s over {len(latencies)} runs")


if __name__ == "__main__":
    main()
