#!/usr/bin/env bash
# ctest MeshFormats.PlyRendersAsObj: scenes/default.json with each of its OBJ meshes converted to
# PLY by tools/obj_to_ply.py (an independent writer) — in ASCII, binary little-endian and binary
# big-endian — renders bit-identically (tools/image_hashes.py) to the scene with the OBJ meshes.
# Sets up numpy and OpenEXR in .venv-tools/ if missing; exits 77 (skipped) where they cannot be
# installed.   tools/test_ply_meshes.sh --penumbra build/penumbra
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
PENUMBRA="$ROOT/build/penumbra"
[ "${1:-}" = "--penumbra" ] && PENUMBRA="$2"
source "$ROOT/tools/venv.sh"
tools_venv "numpy, OpenEXR" numpy "OpenEXR>=3.3,<4" >&2 || { echo "SKIPPED: numpy/OpenEXR not installable here" >&2; exit 77; }
OUT="$(mktemp -d)"
trap 'rm -rf "$OUT"' EXIT
render() {
  "$PENUMBRA" "$1" -q -t 2 --resolution 96x72 --spp 4 -o "$2" --set output.preview=null --aovs depth,normal,albedo
}
render "$ROOT/scenes/default.json" "$OUT/obj.exr"
status=0
for format in ascii binary_little_endian binary_big_endian; do
  mkdir -p "$OUT/$format"
  for obj in $(grep -o '"meshes/[A-Za-z0-9_]*\.obj"' "$ROOT/scenes/default.json" | tr -d '"' | sort -u); do
    name="$(basename "$obj" .obj)"
    "$VENV/bin/python" "$ROOT/tools/obj_to_ply.py" "$ROOT/scenes/$obj" "$OUT/$format/$name.ply" --format "$format"
  done
  sed "s#\"meshes/\([A-Za-z0-9_]*\)\.obj\"#\"$OUT/$format/\1.ply\"#g" "$ROOT/scenes/default.json" > "$OUT/$format/default.json"
  grep -q '\.obj"' "$OUT/$format/default.json" && { echo "an OBJ mesh was not converted" >&2; exit 1; }
  render "$OUT/$format/default.json" "$OUT/$format.exr"
  hashes="$("$VENV/bin/python" "$ROOT/tools/image_hashes.py" "$OUT/obj.exr" "$OUT/$format.exr" | cut -d' ' -f1 | sort -u | wc -l)"
  if [ "$hashes" = 1 ]; then echo "default.json, PLY ($format): bit-identical to OBJ"; else echo "default.json, PLY ($format): DIFFERENT" >&2; status=1; fi
done
exit $status
