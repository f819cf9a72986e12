#!/usr/bin/env python3
"""Sobol′ against jittered-grid camera samples, from the ladders `PARTS=camera
tools/speed_vs_error.sh` rendered (out/convergence/camera_<scene>/convergence.csv, strategies of
tools/convergence_camera.json): per scene, the relMSE of sobol-8 divided by stratified-8's at each
spp of the ladder (equal work per sample: both trace the same rays), and the spp each needs to
relMSE 1e-3 and 1e-4, interpolated log-log on its ladder as convergence.py interpolates seconds.
Below 1, Sobol′ is better; errors at fixed seeds are deterministic, so the machine's load does
not enter.

  .venv-tools/bin/python tools/camera_sampling_table.py [SCENE ...]   (default: the six scenes
  speed_vs_error.sh renders; convergence.py, which it reads with, needs numpy)
"""
import csv
import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from convergence import time_to_error  # noqa: E402

OUT = Path(__file__).resolve().parent.parent / "out" / "convergence"
SCENES = ["compare_cylinders", "default", "cones", "analytic_wall", "whitted", "seed"]


def errors(scene):
    """{strategy: {spp: relMSE}} of one scene's ladder."""
    table = {}
    with open(OUT / f"camera_{scene}" / "convergence.csv") as f:
        for row in csv.DictReader(f):
            spp = int(re.search(r"render\.spp=(\d+)", row["settings"]).group(1))
            table.setdefault(row["strategy"], {})[spp] = float(row["relmse"])
    return table


def main(scenes):
    rows = {scene: errors(scene) for scene in scenes}
    spps = sorted(next(iter(rows.values()))["sobol-8"])
    targets = [1e-3, 1e-4]
    print("| scene | " + " | ".join(f"{s} spp" for s in spps) + " | "
          + " | ".join(f"spp to {t:g}, Sobol′ / grid" for t in targets) + " |")
    print("|---|" + "---:|" * (len(spps) + len(targets)))
    for scene, table in rows.items():
        cells = [f"{table['sobol-8'][s] / table['stratified-8'][s]:.2f}" for s in spps]
        for t in targets:
            need = [time_to_error(spps, [table[k][s] for s in spps], t) for k in ("sobol-8", "stratified-8")]
            cells.append(" / ".join("not reached" if n is None else f"{n:.1f}" for n in need))
        print(f"| {scene} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1:] or SCENES)
