#!/usr/bin/env python3
"""Where a specular scene's instructions go, by ray kind: callgrind on one thread, per camera
sample per pixel ((Ir at 3 spp − Ir at 1 spp)/2, so start-up, loading and the write cancel).

Each render is counted twice, at the scene's render.max_depth and at max_depth 0 (camera hits
only). Accel::intersect's inclusive cost at depth 0 is the camera rays' traversal (Embree, the
shapes' callbacks, the filters); its growth to the full depth is the specular rays' traversal,
split between reflection and refraction rays in proportion to their counts (--stats: per ray the
two cost alike). Accel::occluded's inclusive cost is the shadow rays', at the camera's hits
(depth 0) and after a bounce (the rest). Everything else is shading: hit records, BSDFs, light
samples, the film.

  tools/ray_kind_cost.py scenes/whitted.json --set film.width=160 --set film.height=120
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FUNCTIONS = {"intersect": r"penumbra::Accel::intersect\(", "occluded": r"penumbra::Accel::occluded\("}


def profile(penumbra, scene, overrides, spp):
    """(total Ir, {function group: inclusive Ir}, rays by kind) of one render."""
    with tempfile.TemporaryDirectory() as tmp:
        out, stats = Path(tmp) / "callgrind.out", Path(tmp) / "stats.json"
        cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", str(penumbra), str(scene), "-q",
               "-t", "1", "-o", str(Path(tmp) / "x.exr"), f"--stats={stats}", "--set", "output.preview=null",
               "--spp", str(spp)]
        for o in overrides:
            cmd += ["--set", o]
        subprocess.run(cmd, check=True, capture_output=True)
        text = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", str(out)],
                              check=True, capture_output=True, text=True).stdout
        total = int(re.search(r"^summary:\s+(\d+)", out.read_text(), re.M).group(1))
        groups = {}
        for name, pattern in FUNCTIONS.items():
            # Overloads (the packet and the single occluded) are added; a line is "Ir (pct) file:function".
            groups[name] = sum(int(m.group(1).replace(",", ""))
                               for m in re.finditer(r"^\s*([\d,]+)\s.*?" + pattern, text, re.M))
        return total, groups, json.loads(stats.read_text())["rays"]


def per_spp(penumbra, scene, overrides):
    a, b = profile(penumbra, scene, overrides, 1), profile(penumbra, scene, overrides, 3)
    return ((b[0] - a[0]) / 2, {k: (b[1][k] - a[1][k]) / 2 for k in a[1]},
            {k: (b[2][k] - a[2][k]) / 2 for k in a[2]})


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scene", type=Path)
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--penumbra", type=Path, default=Path(os.environ.get("PENUMBRA_BUILD_DIR", ROOT / "build")) / "penumbra")
    args = p.parse_args(argv[1:])
    total, fn, rays = per_spp(args.penumbra, args.scene, args.set)
    total0, fn0, rays0 = per_spp(args.penumbra, args.scene, args.set + ["render.max_depth=0"])
    specular = fn["intersect"] - fn0["intersect"]
    bounced = rays["reflection"] + rays["refraction"]
    rows = [("camera rays (traversal)", fn0["intersect"], rays["camera"]),
            ("reflection rays (traversal)", specular * rays["reflection"] / max(bounced, 1), rays["reflection"]),
            ("refraction rays (traversal)", specular * rays["refraction"] / max(bounced, 1), rays["refraction"]),
            ("shadow rays at camera hits", fn0["occluded"], rays0["shadow"]),
            ("shadow rays after a bounce", fn["occluded"] - fn0["occluded"], rays["shadow"] - rays0["shadow"]),
            ("shading (everything else)", total - fn["intersect"] - fn["occluded"], None)]
    print(f"Per camera sample per pixel on `{args.scene}` (`{' '.join(argv)}`): callgrind, 1 thread.\n")
    print("| part | MIr per spp | share | rays per spp | Ir per ray |")
    print("|---|---:|---:|---:|---:|")
    for name, ir, n in rows:
        per_ray = f"{ir / n:.0f}" if n else "—"
        count = f"{n:.0f}" if n is not None else "—"
        print(f"| {name} | {ir / 1e6:.2f} | {100 * ir / total:.1f} % | {count} | {per_ray} |")
    print(f"| all | {total / 1e6:.2f} | 100 % | {rays['total']:.0f} | {total / rays['total']:.0f} |")


if __name__ == "__main__":
    main(sys.argv)
