#!/usr/bin/env python3
"""What the compositing AOVs cost: render seconds (penumbra --stats) of a beauty-only render with
two binaries taking turns (a baseline build and this one: the beauty-only path must cost the
same), and of this binary with every compositing AOV on. Medians of --repeats interleaved runs;
quote the ratios, not the seconds (a shared, noisy machine).

    tools/aov_overhead.py --baseline OLD/penumbra [--penumbra build/penumbra] [--scene scenes/default.json]
                          [--repeats 7] [--threads 1] [--resolution 320x240]
"""
import argparse
import json
import statistics
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
LAYERS = "diffuse_direct,specular_direct,reflection,transmission,emission,light_groups,shadow,P,material_id,crypto_material"


def render_seconds(binary, scene, out, threads, resolution, aovs):
    cmd = [binary, scene, "-q", "-t", str(threads), "--resolution", resolution, "-o", out, "--stats",
           "--set", "output.preview=null"]
    if aovs:
        cmd += ["--aovs", aovs]
    stats = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    return stats["seconds"]["render"]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--baseline", required=True)
    parser.add_argument("--penumbra", default=str(ROOT / "build" / "penumbra"))
    parser.add_argument("--scene", default=str(ROOT / "scenes" / "default.json"))
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--resolution", default="320x240")
    args = parser.parse_args()
    runs = {"baseline, beauty": [], "this, beauty": [], "this, all layers": []}
    with tempfile.TemporaryDirectory() as tmp:
        out = str(Path(tmp) / "out.exr")
        for _ in range(args.repeats):
            runs["baseline, beauty"].append(render_seconds(args.baseline, args.scene, out, args.threads, args.resolution, ""))
            runs["this, beauty"].append(render_seconds(args.penumbra, args.scene, out, args.threads, args.resolution, ""))
            runs["this, all layers"].append(render_seconds(args.penumbra, args.scene, out, args.threads, args.resolution, LAYERS))
    base = statistics.median(runs["baseline, beauty"])
    for name, seconds in runs.items():
        median = statistics.median(seconds)
        print(f"{name:18s} median {median:.3f} s  ratio {median / base:.3f}  runs {' '.join(f'{s:.3f}' for s in seconds)}")


if __name__ == "__main__":
    main()
