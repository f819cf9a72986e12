#!/usr/bin/env bash
# ctest Blender.CryptomatteMatteEqualsIdMask: Penumbra's Cryptomatte opened by a real client.
# A small scene (a floor quad, two spheres, a cone: four named objects) is rendered at 96x72
# with --aovs crypto_object,object_id, at 1 spp and at 4 spp; Blender's compositor (PyPI's bpy:
# a Cryptomatte node on the multilayer EXR, tools/blender_cryptomatte.py) picks each object by
# name, and its matte must equal Penumbra's object_id mask of that object pixel for pixel at
# 1 spp, and at 4 spp be a multiple of 1/4 that is 1 only inside the mask and 0 only outside it.
# bpy is a ~400 MB download, so it is installed into .venv-tools/ only with PENUMBRA_BLENDER_TEST=1;
# otherwise, and where it cannot be installed, the test exits 77 (skipped).
#   PENUMBRA_BLENDER_TEST=1 tools/test_blender_cryptomatte.sh --penumbra build/penumbra
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
PENUMBRA="$ROOT/build/penumbra"
[ "${1:-}" = "--penumbra" ] && PENUMBRA="$2"
source "$ROOT/tools/venv.sh"
if [ "${PENUMBRA_BLENDER_TEST:-0}" = 1 ]; then
  tools_venv "bpy, numpy, OpenEXR" "bpy>=5.0,<6" numpy "OpenEXR>=3.3,<4" >&2 || { echo "SKIPPED: bpy (Blender as a Python module) not installable here" >&2; exit 77; }
elif ! "$VENV/bin/python" -c "import bpy, numpy, OpenEXR" 2>/dev/null; then
  echo "SKIPPED: Blender's bpy is not in .venv-tools/; run with PENUMBRA_BLENDER_TEST=1 to install it (~400 MB) and test" >&2
  exit 77
fi
OUT="$(mktemp -d)"
trap 'rm -rf "$OUT"' EXIT
cat > "$OUT/scene.json" <<'JSON'
{
  "film":   {"width": 96, "height": 72},
  "camera": {"position": [0, 2.2, -6], "look_at": [0, 0.6, 0], "vfov": 40},
  "materials": {"grey": {"type": "matte", "color": [0.7, 0.7, 0.7]}, "red": {"type": "matte", "color": [0.8, 0.2, 0.2]}},
  "lights": [{"type": "quad", "corner": [-1, 4, -1], "edge_u": [2, 0, 0], "edge_v": [0, 0, 2], "radiance": [5, 5, 5]}],
  "objects": [
    {"type": "quad", "name": "floor", "corner": [-4, 0, -4], "edge_u": [0, 0, 8], "edge_v": [8, 0, 0], "material": "grey"},
    {"type": "sphere", "name": "left_ball", "center": [-1.2, 0.6, 0], "radius": 0.6, "material": "red"},
    {"type": "sphere", "name": "right_ball", "center": [1.1, 0.5, 0.4], "radius": 0.5, "material": "grey"},
    {"type": "cone", "name": "cone", "base": [0, 0, 1], "top": [0, 1.6, 1], "base_radius": 0.6, "top_radius": 0, "material": "red"}
  ]
}
JSON
names=(floor left_ball right_ball cone)
for spp in 1 4; do
  "$PENUMBRA" "$OUT/scene.json" -q -t 2 --spp "$spp" -o "$OUT/spp$spp.exr" --set output.preview=null --aovs crypto_object,object_id
  "$VENV/bin/python" "$ROOT/tools/blender_cryptomatte.py" "$OUT/spp$spp.exr" --spp "$spp" --objects "${names[@]}" --check "${names[@]}"
done
