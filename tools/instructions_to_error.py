#!/usr/bin/env python3
"""Instructions to reach a relMSE target, per strategy: the noise-free companion of
tools/convergence.py's seconds on a shared machine.

For each strategy of a convergence config, callgrind counts the instructions of one render at
1, 2 and 9 spp on one thread (1×1, 1×2 and 3×3 strata: render.spp is rounded up to a grid, so 10
would take 12). A pixel's first two samples cost `first` = Ir(2) − Ir(1) each and every later
one `later` = (Ir(9) − Ir(2))/7 (they differ where render.shadow_samples.reuse skips
rays after two agreeing samples; for the other strategies they are equal), so N samples cost
first·min(N, 2) + later·max(N − 2, 0) with start-up, loading and the EXR write cancelled. The
relMSE of each rung comes from a convergence.py run's CSV (deterministic: one render per rung,
fixed seed); the samples at a target (the grid's count of each rung: 32 spp are 5×7 = 35) are
log-log interpolated between rungs as convergence.py interpolates seconds.

  tools/instructions_to_error.py scenes/analytic_wall.json --config tools/convergence_shadows.json \\
      --csv out/convergence/analytic_wall/convergence.csv --set film.width=192 --set film.height=144

Prints a markdown table (and --markdown-out FILE writes it). Needs valgrind.
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import convergence  # noqa: E402  (its config reader and interpolation)

ROOT = Path(__file__).resolve().parent.parent


def instructions(penumbra, scene, overrides, spp):
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "callgrind.out"
        cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", str(penumbra), str(scene), "-q",
               "-t", "1", "-o", str(Path(tmp) / "x.exr"), "--set", "output.preview=null", "--spp", str(spp)]
        for o in overrides:
            cmd += ["--set", o]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:
            sys.exit(f"instructions_to_error: failed: {' '.join(cmd)}\n{proc.stderr[-2000:]}")
        m = re.search(r"^summary:\s+(\d+)", out.read_text(), re.M)
        return int(m.group(1))


def samples(spp):
    """Camera samples the stratum grid takes for render.spp (integrator/pixel_sampler.h)."""
    nx = max(1, math.isqrt(spp))
    return nx * -(-spp // nx)


def spp_at(spps, errors, target):
    """convergence.time_to_error with spp in place of seconds."""
    return convergence.time_to_error(spps, errors, target)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scene", type=Path)
    p.add_argument("--config", type=Path, required=True)
    p.add_argument("--csv", type=Path, required=True, help="convergence.py's CSV for this scene and config")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--targets", type=lambda s: [float(v) for v in s.split(",")], default=[1e-3, 1e-4])
    p.add_argument("--penumbra", type=Path, default=Path(os.environ.get("PENUMBRA_BUILD_DIR", ROOT / "build")) / "penumbra")
    p.add_argument("--markdown-out", type=Path)
    p.add_argument("--strategies", type=lambda s: s.split(","), help="only these of the config (comma-separated)")
    args = p.parse_args(argv[1:])
    _, strategies = convergence.load_config(args.config)
    rows = list(csv.DictReader(open(args.csv)))
    lines = [f"Instructions to relMSE on `{args.scene}` (`{' '.join(sys.argv)}`): callgrind, 1 thread; Ir per "
             f"sample of a pixel's first two and of later ones (tools/instructions_to_error.py says how); relMSE "
             f"per rung from `{args.csv}`.", "",
             "| strategy | MIr per sample, first / later | " +
             " | ".join(f"samples to {t:g} | GIr to {t:g}" for t in args.targets) + " |",
             "|---|---:|" + "---:|---:|" * len(args.targets)]
    first = {}
    for name, spec in strategies.items():
        if spec["renderer"] != "penumbra" or (args.strategies and name not in args.strategies):
            continue
        common = [s for s in spec["rungs"][0] if not s.startswith("render.spp=")]
        mine = [r for r in rows if r["strategy"] == name]
        spps = [samples(int(re.search(r"render\.spp=(\d+)", r["settings"]).group(1))) for r in mine]
        errors = [float(r["relmse"]) for r in mine]
        overrides = args.set + common
        ir = {n: instructions(args.penumbra, args.scene, overrides, n) for n in (1, 2, 9)}
        first_cost, later_cost = ir[2] - ir[1], (ir[9] - ir[2]) / 7
        cells = [f"{first_cost / 1e6:.1f} / {later_cost / 1e6:.1f}"]
        for t in args.targets:
            n = spp_at(spps, errors, t)
            if n is None:
                cells += ["not reached", "—"]
                continue
            cost = first_cost * min(n, 2) + later_cost * max(n - 2, 0)
            first.setdefault(t, cost)
            cells += [f"{n:.3g}", f"{cost / 1e9:.3g} ({cost / first[t]:.2f}×)"]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
        print(lines[-1], file=sys.stderr)
    table = "\n".join(lines) + "\n"
    print(table)
    if args.markdown_out:
        args.markdown_out.write_text(table)


if __name__ == "__main__":
    main(sys.argv)
