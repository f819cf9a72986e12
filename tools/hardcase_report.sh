#!/usr/bin/env bash
# The hard-case report: builds hardcase_report (tools/hardcases/) in build/ (configured as
# tools/setup.sh does, Release with Ninja, if it is not yet) and writes its markdown to
# tools/reports/hardcases.md, under a header with the command, the machine and the date. The
# page is written to a temporary file and renamed, so a failed run leaves the old one in place.
# Single-threaded; about half a minute on an idle core. Packages: tools/setup.sh installs them.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/tools/build_targets.sh"
OUT="$ROOT/tools/reports/hardcases.md"

build_targets hardcase_report

BUILD_TYPE="$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$BUILD_DIR/CMakeCache.txt")"
CPU="$(lscpu | sed -n 's/^Model name: *//p' | head -n 1)"
COMMIT="$(git -C "$ROOT" describe --always --dirty 2>/dev/null || echo unknown)"
COMMAND="tools/hardcase_report.sh"
if [ -n "${PENUMBRA_BUILD_DIR:-}" ]; then COMMAND="PENUMBRA_BUILD_DIR=${PENUMBRA_BUILD_DIR#"$ROOT"/} $COMMAND"; fi

mkdir -p "$(dirname "$OUT")"
TMP="$(mktemp "$OUT.XXXXXX")"
trap 'rm -f "$TMP"' EXIT
{
  echo "# Hard cases: our analytic intersectors against the textbook float formulas"
  echo
  echo "Made by \`$COMMAND\` (\`hardcase_report\`, ${BUILD_TYPE:-unknown} build, commit $COMMIT)"
  echo "on $(date -u '+%Y-%m-%d %H:%M UTC'), $CPU, $(nproc) logical CPUs (\`nproc\`), one thread"
  echo "(load average $(cut -d' ' -f1-3 /proc/loadavg) when it started; timings are higher and noisier on a busy machine)."
  echo "The cases are those of \`shared/HARD_CASES.md\`; the code that makes this page is"
  echo "\`tools/hardcases/hardcase_report.cpp\`, on the unit tests' support code (\`tests/base/support/\`)."
  echo
  "$BUILD_DIR/hardcase_report"
} > "$TMP"
chmod 644 "$TMP"
mv "$TMP" "$OUT"
trap - EXIT
echo "Wrote $OUT" >&2
