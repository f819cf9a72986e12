#!/usr/bin/env python3
"""The README's Penumbra-against-Mitsuba table, from the reports tools/speed_vs_error.sh wrote
(tools/reports/convergence_mitsuba_<name>.md): per scene and target, Penumbra's seconds at its
defaults (penumbra-fixed-8) and Mitsuba's, both interpolated between rungs as convergence.py
does, their ratio, and in brackets the cheapest measured render at or below the target.

  tools/mitsuba_table.py [NAME ...]     (default: the five scenes speed_vs_error.sh compares)
"""
import re
import sys
from pathlib import Path

REPORTS = Path(__file__).resolve().parent / "reports"
SCENES = {"cylinders": "compare_cylinders.json", "cones": "compare_cones.json", "cones_scene": "cones.json",
          "analytic_wall": "analytic_wall.json", "default_quad_light": "default.json, quad light only"}
OURS, THEIRS = "penumbra-fixed-8", "mitsuba-direct"


def tables(text):
    """(targets, {strategy: [seconds text per target]}, [(strategy, settings, seconds, relMSE)])."""
    head = re.search(r"\| strategy \| relMSE ([^|]+) \| relMSE ([^|]+) \|", text)
    targets = [float(head.group(1)), float(head.group(2))]
    reach = {m.group(1): [m.group(2).strip(), m.group(3).strip()]
             for m in re.finditer(r"^\| ([\w-]+) \| ([^|`]+) \| ([^|`]+) \|$", text, re.M)}
    renders = [(m.group(1), m.group(2), float(m.group(3)), float(m.group(4)))
               for m in re.finditer(r"^\| ([\w-]+) \| `([^`]*)` \| ([\d.e+-]+) \| [^|]+ \| [^|]+ \| ([\d.e+-]+) \|",
                                    text, re.M)]
    return targets, reach, renders


def seconds(cell):
    """A 'Seconds to reach' cell as a number (≤ x: the first rung already reached it), or None."""
    m = re.match(r"(≤ )?([\d.e+-]+)$", cell)
    return float(m.group(2)) if m else None


def cheapest(renders, strategy, target):
    hits = [(s, settings) for name, settings, s, e in renders if name == strategy and e <= target]
    if not hits:
        return "not reached"
    s, settings = min(hits)
    spp = re.search(r"spp=(\d+)", settings).group(1)
    return f"{spp} spp, {s:.3g}"


def main(names):
    print("| scene | target | Penumbra | Mitsuba 3 | ratio |")
    print("|---|---|---|---|---|")
    for name in names:
        targets, reach, renders = tables((REPORTS / f"convergence_mitsuba_{name}.md").read_text())
        for i, target in enumerate(targets):
            ours, theirs = reach[OURS][i], reach[THEIRS][i]
            a, b = seconds(ours), seconds(theirs)
            ratio = "n/a" if a is None or b is None else f"{'≤ ' if ours.startswith('≤') else ''}{a / b:.2f}×"
            print(f"| `{SCENES.get(name, name)}` | {target:g} | {ours} ({cheapest(renders, OURS, target)}) | "
                  f"{theirs} ({cheapest(renders, THEIRS, target)}) | **{ratio}** |")


if __name__ == "__main__":
    main(sys.argv[1:] or list(SCENES))
