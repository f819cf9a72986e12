#!/usr/bin/env python3
"""The scaling plot: reads {label: [[threads, render efficiency, process efficiency], ...]} as
JSON on stdin and draws both efficiencies against threads to the PNG named on the command line.
Run by tools/scaling with the shared .venv-tools' Python, which has matplotlib."""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

plot = json.load(sys.stdin)
fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
for label, points in sorted(plot.items()):
    threads = [p[0] for p in points]
    axes[0].plot(threads, [100 * p[1] for p in points], marker="o", ms=3, label=label)
    axes[1].plot(threads, [100 * p[2] for p in points], marker="o", ms=3, label=label)
for ax, title in zip(axes, ["render phase", "whole process"]):
    ax.set_xscale("log", base=2)
    ax.set_xlabel("threads")
    ax.set_title(f"predicted efficiency, {title}")
    ax.axhline(90, color="grey", lw=0.5, ls="--")
    ax.grid(alpha=0.3)
axes[0].set_ylabel("efficiency %")
axes[1].legend(fontsize=7)
fig.tight_layout()
fig.savefig(sys.argv[1], dpi=110)
