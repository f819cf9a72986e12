#!/usr/bin/env bash
# Renders every shipped scene (scenes/*.json) at its own settings and a fixed seed with the
# binary in the build folder, with every AOV, and prints one image hash per scene
# (tools/image_hashes.py: windows, channel names and types and every pixel's bytes; no header
# attributes). Compare the output of two commits to prove a refactor kept the images:
#   tools/image_hashes.sh > before.txt; (change, rebuild); tools/image_hashes.sh | diff before.txt -
# Then four sampling variants of two scenes at 160x120 (ratio estimator, solid angle, adaptive
# shadows, adaptive anti-aliasing). Extra arguments go to the shipped scenes' penumbra calls (e.g. --resolution 160x120 for a quick check).
# PENUMBRA_BUILD_DIR picks the build folder (build/).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD_DIR="${PENUMBRA_BUILD_DIR:-$ROOT/build}"
source "$ROOT/tools/venv.sh"
tools_venv "OpenEXR, numpy" numpy "OpenEXR>=3.3,<4"
OUT="$(mktemp -d)"
trap 'rm -rf "$OUT"' EXIT
cd "$ROOT"
for scene in scenes/*.json; do
  name="$(basename "$scene" .json)"
  "$BUILD_DIR/penumbra" "$scene" -q --seed 7 -t 2 -o "$OUT/$name.exr" \
    --set output.preview=null --aovs depth,normal,albedo,samples,spp,error "$@"
done
# The sampling strategies the shipped scenes leave off, on two scenes, at a small size.
variant() {
  local scene="$1" tag="$2"; shift 2
  "$BUILD_DIR/penumbra" "scenes/$scene.json" -q --seed 7 -t 2 -o "$OUT/$scene-$tag.exr" \
    --set output.preview=null --aovs depth,normal,albedo,samples,spp,error --resolution 160x120 "$@"
}
for scene in default seed; do
  variant "$scene" ratio --set render.estimator='"ratio"'
  variant "$scene" solid-angle --set render.light_sampling='"solid_angle"'
  variant "$scene" adaptive-shadows --set render.shadow_samples='{"min":4,"max":32,"tolerance":0.05}'
  variant "$scene" adaptive-aa --set render.adaptive='{"max_spp":64,"target_error":0.05}'
done
cd "$OUT"
"$VENV/bin/python" "$ROOT/tools/image_hashes.py" *.exr
