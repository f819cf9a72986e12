#!/usr/bin/env bash
# Regenerates the README's speed-against-error tables.
#  1. For each scene below, a reference and the strategy ladders of
#     tools/convergence_strategies.json at 192×144, 2 threads, timings as medians of 3 runs, via
#     tools/convergence.sh. Tables go to tools/reports/convergence_<scene>.md, plots and CSVs to
#     out/convergence/<scene>/ (the plot is copied beside the table).
#  2. Penumbra against Mitsuba 3 on the five diffuse soft-shadow scenes at 512×384, 2 threads
#     (tools/convergence_mitsuba.json; needs Mitsuba in .venv-tools/, which tools/compare_mitsuba.sh
#     installs) →
#     tools/reports/convergence_mitsuba_<scene>.{md,png}.
#  3. The per-pixel shadow strategies (tools/convergence_shadows.json) on analytic_wall and default,
#     and the counts after a specular bounce (tools/convergence_specular.json) on whitted, 192×144 →
#     tools/reports/convergence_{shadows,specular}_<scene>.md (tools/reports/shadows.md reads them).
#  4. Penumbra against pbrt-v3's Whitted integrator on issue 13's Whitted scene at 400×300 and on
#     compare_cylinders.json at 512×384 (tools/convergence_pbrt.json: both timed as CPU time of
#     the whole process less a one-pixel run) → tools/reports/convergence_pbrt_{whitted,cylinders}.{md,png}. pbrt-v3 is not in Debian and is not
#     built here: give its binary as PENUMBRA_PBRT (README, "Against pbrt-v3"); skipped without.
# Extra arguments go to every convergence.py call (e.g. --repeats 5). About 60 minutes on 2 cores.
# PARTS picks the parts to run (default "ladders mitsuba shadows pbrt"; "camera" only when named), e.g. PARTS=mitsuba.
set -euo pipefail
PARTS="${PARTS:-ladders mitsuba shadows pbrt}"
part() { [[ " $PARTS " == *" $1 "* ]]; }
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$ROOT/tools/reports"
# analytic_wall and whitted: issue 13's analytic-heavy matte scene and its Whitted scene (glass, mirror).
if part ladders; then for scene in default cones seed analytic_wall whitted; do
  "$ROOT/tools/convergence.sh" "$ROOT/scenes/$scene.json" --config "$ROOT/tools/convergence_strategies.json" \
    --set film.width=192 --set film.height=144 --targets 1e-3,1e-4 --threads 2 --repeats 3 \
    --markdown-out "$ROOT/tools/reports/convergence_$scene.md" "$@"
  cp "$ROOT/out/convergence/$scene/convergence.png" "$ROOT/tools/reports/convergence_$scene.png"
done; fi
# name, scene, extra overrides. The default scene goes without its point light: in Mitsuba the
# quad light's rectangle would shadow it (in Penumbra lights cast no shadows), so the two
# renderers would converge to images that differ in about 1 % of the pixels.
mitsuba_compare() {
  local name="$1" scene="$2"
  shift 2
  "$ROOT/tools/convergence.sh" "$ROOT/scenes/$scene" --config "$ROOT/tools/convergence_mitsuba.json" \
    --set film.width=512 --set film.height=384 --targets 1e-3,1e-4 --threads 2 --repeats 3 \
    --out-dir "$ROOT/out/convergence/mitsuba_$name" --markdown-out "$ROOT/tools/reports/convergence_mitsuba_$name.md" "$@"
  cp "$ROOT/out/convergence/mitsuba_$name/convergence.png" "$ROOT/tools/reports/convergence_mitsuba_$name.png"
}
if part mitsuba; then
  mitsuba_compare cylinders compare_cylinders.json "$@"
  mitsuba_compare cones compare_cones.json "$@"
  mitsuba_compare cones_scene cones.json "$@"
  mitsuba_compare analytic_wall analytic_wall.json "$@"
  mitsuba_compare default_quad_light default.json \
    --set 'lights=[{"type": "quad", "corner": [-0.9, 3.6, -1.2], "edge_u": [1.8, 0, 0], "edge_v": [0, 0, 1.2], "radiance": [14, 13, 12]}]' "$@"
fi
# Camera samples: Sobol′ (the default) against the jittered grid, relMSE at equal spp on six
# scenes at 128×96 → tools/reports/convergence_camera_<scene>.md; tools/camera_sampling_table.py
# prints the ratios (tools/reports/camera_sampling.md).
if part camera; then for scene in compare_cylinders default cones analytic_wall whitted seed; do
  "$ROOT/tools/convergence.sh" "$ROOT/scenes/$scene.json" --config "$ROOT/tools/convergence_camera.json" \
    --set film.width=128 --set film.height=96 --targets 1e-3,1e-4 --threads 2 --repeats 1 \
    --out-dir "$ROOT/out/convergence/camera_$scene" --markdown-out "$ROOT/tools/reports/convergence_camera_$scene.md" "$@"
done; fi
if part shadows; then for pair in shadows:analytic_wall shadows:default specular:whitted; do
  config="${pair%%:*}" scene="${pair#*:}"
  "$ROOT/tools/convergence.sh" "$ROOT/scenes/$scene.json" --config "$ROOT/tools/convergence_$config.json" \
    --set film.width=192 --set film.height=144 --targets 1e-3,1e-4 --threads 2 --repeats 3 \
    --out-dir "$ROOT/out/convergence/${config}_$scene" --markdown-out "$ROOT/tools/reports/convergence_${config}_$scene.md" "$@"
  cp "$ROOT/out/convergence/${config}_$scene/convergence.png" "$ROOT/tools/reports/convergence_${config}_$scene.png"
done; fi
# name, scene, extra overrides: issue 13's Whitted scene at its own 400×300, and a diffuse one
# at the Mitsuba comparison's 512×384.
pbrt_compare() {
  local name="$1" scene="$2"
  shift 2
  "$ROOT/tools/convergence.sh" "$ROOT/scenes/$scene" --config "$ROOT/tools/convergence_pbrt.json" \
    --targets 1e-3,1e-4 --threads 2 --repeats 3 --out-dir "$ROOT/out/convergence/pbrt_$name" \
    --markdown-out "$ROOT/tools/reports/convergence_pbrt_$name.md" "$@"
  cp "$ROOT/out/convergence/pbrt_$name/convergence.png" "$ROOT/tools/reports/convergence_pbrt_$name.png"
}
if part pbrt; then
  if [ -x "${PENUMBRA_PBRT:-}" ]; then
    pbrt_compare whitted whitted.json "$@"
    pbrt_compare cylinders compare_cylinders.json --set film.width=512 --set film.height=384 "$@"
  else
    echo "speed_vs_error: part pbrt skipped: PENUMBRA_PBRT is not a pbrt-v3 binary (README, \"Against pbrt-v3\")" >&2
  fi
fi
