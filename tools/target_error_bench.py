#!/usr/bin/env python3
"""render.target_error against the truth: for each scene and target, renders with
render.target_error (at the --set globals, e.g. 192×144) and reports the spp it chose, its rounds,
the relMSE it estimated from the two halves of its samples, and the true relMSE against the
reference that tools/convergence.py rendered for that scene (OUT/reference.exr of a
tools/convergence_target.json run). Work: the samples it took against the samples a plain render
of the same strategy needs for the target (`render.spp` interpolated log-log on the convergence
CSV's ladder of that strategy, as tools/instructions_to_error.py does): a sample costs the same in
both, so their ratio is the overhead of rendering to a target, rounding and the halves included.

  tools/target_error_bench.py scenes/default.json --out-dir out/convergence/target_default \\
      --set film.width=192 --set film.height=144 --targets 1e-3,1e-4

Prints a markdown table (--markdown-out FILE also writes it).
"""
import argparse
import csv
import json
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import convergence  # noqa: E402  (relMSE, reading EXRs, interpolation)
import instructions_to_error  # noqa: E402  (the stratum grid's sample counts)

ROOT = Path(__file__).resolve().parent.parent


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scene", type=Path)
    p.add_argument("--out-dir", type=Path, required=True, help="a convergence.py --out-dir with reference.exr and convergence.csv")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--targets", type=lambda s: [float(v) for v in s.split(",")], default=[1e-3, 1e-4])
    p.add_argument("-t", "--threads", type=int, default=2)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--penumbra", type=Path, default=Path(os.environ.get("PENUMBRA_BUILD_DIR", ROOT / "build")) / "penumbra")
    p.add_argument("--markdown-out", type=Path)
    args = p.parse_args(argv[1:])
    ref = convergence.read_rgb(args.out_dir / "reference.exr")
    rows = list(csv.DictReader(open(args.out_dir / "convergence.csv")))
    lines = [f"`{args.scene}`, {' '.join(args.set)} (`{' '.join(sys.argv)}`):", "",
             "| target | shadow rays | spp chosen | rounds (spp: estimate) | estimated relMSE | true relMSE | "
             "true / target | plain render's spp to target | work ratio |",
             "|---:|---:|---:|---|---:|---:|---:|---:|---:|"]
    for target in args.targets:
        with tempfile.TemporaryDirectory() as tmp:
            exr = Path(tmp) / "x.exr"
            stats, _ = convergence.render(args.penumbra, args.scene, exr,
                                       args.set + [f"render.target_error={target}", f"render.seed={args.seed}"]
                                       + convergence.TOOL_OVERRIDES, args.threads)
            image = convergence.read_rgb(exr)
        true = convergence.relmse(image, ref)
        # The plain Sobol′ render with the shadow rays it chose (tools/convergence_target.json's names):
        # the most common count per shading point, e.g. "8-15" for 8.
        histogram = {k: v for k, v in stats["shadow_rays_per_point"].items() if k != "0"}
        strategy = f"sobol-{max(histogram, key=histogram.get).split('-')[0]}"
        mine = [r for r in rows if r["strategy"] == strategy]
        spps = [instructions_to_error.samples(int(re.search(r"render\.spp=(\d+)", r["settings"]).group(1))) for r in mine]
        direct = convergence.time_to_error(spps, [float(r["relmse"]) for r in mine], target)
        spp = stats["image"]["spp"]
        rounds = ", ".join(f"{r['spp']}: {r['estimated_relmse']:.3g}" for r in stats["target"]["rounds"])
        lines.append(f"| {target:g} | {strategy} | {spp} | {rounds} | {stats['target']['estimated_relmse']:.3g} | "
                     f"{true:.3g} | {true / target:.2f} | {direct:.3g} | {spp / direct:.2f} |"
                     if direct else f"| {target:g} | {strategy} | {spp} | {rounds} | "
                     f"{stats['target']['estimated_relmse']:.3g} | {true:.3g} | {true / target:.2f} | not reached | — |")
        print(lines[-1], file=sys.stderr)
    table = "\n".join(lines) + "\n"
    print(table)
    if args.markdown_out:
        args.markdown_out.write_text(table)


if __name__ == "__main__":
    main(sys.argv)
