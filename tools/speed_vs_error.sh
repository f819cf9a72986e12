#!/usr/bin/env bash
# Regenerates the README's speed-against-error tables: for each scene below, a reference and
# the strategy ladders of tools/convergence_strategies.json at 192×144, 2 threads, timings as
# medians of 3 runs, via tools/convergence.sh. Tables go to tools/reports/convergence_<scene>.md,
# plots and CSVs to out/convergence/<scene>/.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$ROOT/tools/reports"
for scene in default cones seed; do
  "$ROOT/tools/convergence.sh" "$ROOT/scenes/$scene.json" --config "$ROOT/tools/convergence_strategies.json" \
    --set film.width=192 --set film.height=144 --targets 1e-3,1e-4 --threads 2 --repeats 3 \
    --markdown-out "$ROOT/tools/reports/convergence_$scene.md" "$@"
  cp "$ROOT/out/convergence/$scene/convergence.png" "$ROOT/tools/reports/convergence_$scene.png"
done
