#!/usr/bin/env bash
# Start-up cost of the renderer (tools/startup_bench.py): libraries loaded, `penumbra --version`
# and a 16x12, 1 spp render of scenes/default.json, wall time and peak RSS, medians of 20 runs,
# for an older binary against the one in the build folder, in one run; and what each library
# set costs an empty program. Writes the tables to tools/reports/startup.md. Copy the older
# binary aside first if its build folder is rebuilt meanwhile:
#   cp OTHER_CHECKOUT/build/penumbra /tmp/penumbra-old; tools/startup_bench.sh /tmp/penumbra-old
# Arguments: [OLD_BINARY (default /tmp/penumbra-old)] [RUNS (default 20)].
# PENUMBRA_BUILD_DIR picks the build folder (build/); the new binary is built when missing.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD_DIR="${PENUMBRA_BUILD_DIR:-$ROOT/build}"
OLD="${1:-/tmp/penumbra-old}"
RUNS="${2:-20}"
[ -x "$OLD" ] || { echo "startup_bench: no binary at $OLD (see the comment at the top)" >&2; exit 2; }
[ -x "$BUILD_DIR/penumbra" ] || "$ROOT/tools/setup.sh" penumbra
[ -x /usr/bin/time ] || { echo "startup_bench: needs GNU time (Debian package time)" >&2; exit 2; }
COMMIT="$(git -C "$ROOT" rev-parse --short HEAD)$(git -C "$ROOT" diff --quiet HEAD -- || echo -dirty)"
python3 "$ROOT/tools/startup_bench.py" --root "$ROOT" --runs "$RUNS" --commit "$COMMIT" \
  --command "tools/startup_bench.sh $*" \
  --label "old=$OLD" --label "new=$BUILD_DIR/penumbra" --out "$ROOT/tools/reports/startup.md"
