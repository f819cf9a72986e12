#!/usr/bin/env bash
# Renders every shipped scene (scenes/*.json) at its own settings and a fixed seed with the
# binary in the build folder, with every AOV, and prints one image hash per scene
# (tools/image_hashes.py: windows, channel names and types and every pixel's bytes; no header
# attributes). Compare the output of two commits to prove a refactor kept the images:
#   tools/image_hashes.sh > before.txt; (change, rebuild); tools/image_hashes.sh | diff before.txt -
# Extra arguments go to every penumbra call (e.g. --resolution 160x120 for a quick check).
# PENUMBRA_BUILD_DIR picks the build folder (build/).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD_DIR="${PENUMBRA_BUILD_DIR:-$ROOT/build}"
VENV="$ROOT/.venv-tools"
if ! "$VENV/bin/python" -c "import OpenEXR, numpy" 2>/dev/null; then
  mkdir -p "$VENV"
  flock "$VENV" bash -c '[ -x "$1/bin/python" ] || python3 -m venv "$1"' _ "$VENV"
  flock "$VENV" "$VENV/bin/pip" install -q --disable-pip-version-check numpy "OpenEXR>=3.3,<4" >&2
fi
OUT="$(mktemp -d)"
trap 'rm -rf "$OUT"' EXIT
cd "$ROOT"
for scene in scenes/*.json; do
  name="$(basename "$scene" .json)"
  "$BUILD_DIR/penumbra" "$scene" -q --seed 7 -t 2 -o "$OUT/$name.exr" \
    --set output.preview=null --aovs depth,normal,albedo,samples,spp,error "$@"
done
cd "$OUT"
"$VENV/bin/python" "$ROOT/tools/image_hashes.py" *.exr
