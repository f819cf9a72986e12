#!/usr/bin/env bash
# ctest BulkSets.RenderAsTheirObjects: every shipped scene with analytic shapes or instances, rewritten by
# tools/bulk.py with its shapes as .npy bulk sets, renders bit-identically (tools/image_hashes.py)
# to the scene itself. Sets up numpy and OpenEXR in .venv-tools/ if missing; exits 77 (skipped)
# where they cannot be installed.   tools/test_bulk_sets.sh --penumbra build/penumbra
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
PENUMBRA="$ROOT/build/penumbra"
[ "${1:-}" = "--penumbra" ] && PENUMBRA="$2"
source "$ROOT/tools/venv.sh"
tools_venv "numpy, OpenEXR" numpy "OpenEXR>=3.3,<4" >&2 || { echo "SKIPPED: numpy/OpenEXR not installable here" >&2; exit 77; }
OUT="$(mktemp -d)"
trap 'rm -rf "$OUT"' EXIT
status=0
for scene in cones seed compare_cones compare_cylinders forest; do
  "$VENV/bin/python" "$ROOT/tools/bulk.py" from-json "$ROOT/scenes/$scene.json" "$OUT/$scene" >/dev/null
  for variant in "$ROOT/scenes/$scene.json" "$OUT/$scene/scene.json"; do
    tag=$([ "$variant" = "$ROOT/scenes/$scene.json" ] && echo objects || echo sets)
    "$PENUMBRA" "$variant" -q -t 2 --resolution 96x72 --spp 4 -o "$OUT/$scene-$tag.exr" \
      --set output.preview=null --aovs depth,normal,albedo
  done
  hashes="$("$VENV/bin/python" "$ROOT/tools/image_hashes.py" "$OUT/$scene-objects.exr" "$OUT/$scene-sets.exr" | cut -d' ' -f1 | sort -u | wc -l)"
  if [ "$hashes" = 1 ]; then echo "$scene: sets and objects bit-identical"; else echo "$scene: DIFFERENT" >&2; status=1; fi
done
exit $status
