#!/usr/bin/env bash
# Runs tools/convergence.py (speed against error of sampling strategies) in a Python venv at
# .venv-tools/ in the repository root, creating it and installing numpy, matplotlib, OpenEXR,
# pytest and (optionally: FLIP is reported as n/a without it) flip-evaluator 1.7 when missing
# (FLIP pinned so that its numbers compare across machines).
# Where Mitsuba is installed in the venv (tools/compare_mitsuba.sh installs it), sets up LLVM
# for its llvm_ad_rgb variant as compare_mitsuba.sh does (tools/mitsuba_llvm.sh), for configs
# with Mitsuba strategies such as tools/convergence_mitsuba.json.
# Builds build/penumbra with tools/setup.sh when it is missing. Arguments go to the tool, e.g.
#   tools/convergence.sh scenes/default.json --set film.width=256 --set film.height=192
# `tools/convergence.sh --test` runs the metric tests (tools/test_convergence.py) instead.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
VENV="$ROOT/.venv-tools"
PY="$VENV/bin/python"

if [ ! -x "$PY" ]; then
  echo "convergence: creating $VENV" >&2
  python3 -m venv "$VENV"
  # Keep the venv out of git whatever .gitignore says (as Python 3.13's venv does itself).
  echo '*' > "$VENV/.gitignore"
fi
if ! "$PY" -c 'import numpy, matplotlib, OpenEXR, pytest' 2>/dev/null; then
  echo "convergence: installing numpy, matplotlib, OpenEXR, pytest into $VENV" >&2
  "$PY" -m pip install --quiet numpy matplotlib 'OpenEXR>=3.3' pytest >&2
fi
if ! "$PY" -c 'import flip_evaluator' 2>/dev/null; then
  "$PY" -m pip install --quiet flip-evaluator==1.7 >&2 \
    || echo "convergence: flip-evaluator not installed; the flip column will say n/a" >&2
fi
if "$PY" -c 'import mitsuba' 2>/dev/null; then
  source "$ROOT/tools/mitsuba_llvm.sh"
  setup_llvm
fi

if [ "${1:-}" = "--test" ]; then
  shift
  exec "$PY" -m pytest -q "$ROOT/tools/test_convergence.py" "$@"
fi
[ -x "${PENUMBRA_BUILD_DIR:-$ROOT/build}/penumbra" ] || "$ROOT/tools/setup.sh"
exec "$PY" "$ROOT/tools/convergence.py" "$@"
