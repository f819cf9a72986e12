#!/usr/bin/env bash
# Penumbra agrees with Mitsuba 3 per pixel, within the noise of both, on the matte comparison
# scenes (soft shadows from cylinders and cones; tools/compare_mitsuba.py says how it decides).
# Exit status: 0 all agree, 1 a scene disagrees or fails, 77 Mitsuba cannot be installed or
# imported here (ctest: SKIP_RETURN_CODE 77). Takes one to two minutes on two cores.
set -uo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SCENES=(scenes/compare_cylinders.json scenes/compare_cones.json)

status=0
for scene in "${SCENES[@]}"; do
  echo "== $scene"
  "$ROOT/tools/compare_mitsuba.sh" "$ROOT/$scene" --out-dir "$ROOT/out/mitsuba_test/$(basename "$scene" .json)" "$@"
  rc=$?
  [ "$rc" -eq 77 ] && exit 77
  [ "$rc" -ne 0 ] && status=1
done
if [ "$status" -eq 0 ]; then
  echo "test_mitsuba_agreement: all scenes agree"
else
  echo "test_mitsuba_agreement: FAILED (a scene disagrees or did not render)" >&2
fi
exit "$status"
