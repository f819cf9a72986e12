#!/usr/bin/env bash
# Compares Penumbra with Mitsuba 3 on a matte scene (tools/compare_mitsuba.py; its options pass
# through):   tools/compare_mitsuba.sh SCENE.json [--runs K] [--threads N] [--variant V] ...
#
# Sets up what it needs first, idempotently: the Penumbra build (tools/setup.sh) if the binary is
# missing, the Python venv .venv-tools/ (shared with other tools) with mitsuba, numpy and
# OpenEXR, and Debian's libllvm19 for Mitsuba's llvm_ad_rgb variant (without it the comparison
# falls back to scalar_rgb). When Mitsuba cannot be installed or imported it prints
# "SKIPPED: mitsuba not installable here: <reason>" and exits 77 (ctest's skip code).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="$ROOT/.venv-tools"
PY="$VENV/bin/python"
PIP_PACKAGES=("mitsuba>=3.5,<4" "numpy" "OpenEXR>=3.3,<4")

skip() {
  echo "SKIPPED: mitsuba not installable here: $*" >&2
  exit 77
}

last_line() { tail -n 1 "$1" | cut -c1-300; }

python_ready() { [ -x "$PY" ] && "$PY" -c "import mitsuba, numpy, OpenEXR; OpenEXR.File" 2>/dev/null; }

setup_venv() {
  python_ready && return 0
  local log
  log="$(mktemp)"
  mkdir -p "$VENV"
  # The lock keeps two tools from building the shared venv at once.
  if ! flock "$VENV" bash -c '[ -x "$1/bin/python" ] || python3 -m venv "$1"' _ "$VENV" >"$log" 2>&1; then
    skip "cannot create $VENV: $(last_line "$log")"
  fi
  echo "compare_mitsuba: installing ${PIP_PACKAGES[*]} into $VENV" >&2
  if ! flock "$VENV" "$VENV/bin/pip" install -q --disable-pip-version-check "${PIP_PACKAGES[@]}" >"$log" 2>&1; then
    skip "pip install failed: $(last_line "$log")"
  fi
  "$PY" -c "import mitsuba, numpy, OpenEXR; OpenEXR.File" >"$log" 2>&1 || skip "import failed: $(last_line "$log")"
  rm -f "$log"
}

# setup_llvm: libllvm19 for the llvm_ad_rgb variant, DRJIT_LIBLLVM_PATH.
source "$ROOT/tools/mitsuba_llvm.sh"

[ -x "$ROOT/build/penumbra" ] || "$ROOT/tools/setup.sh"
setup_venv
setup_llvm
exec "$PY" "$ROOT/tools/compare_mitsuba.py" "$@"
