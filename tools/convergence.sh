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
source "$ROOT/tools/venv.sh"  # tools_venv: the shared .venv-tools/, installs under its lock
PY="$VENV/bin/python"
if ! tools_venv "numpy, matplotlib, OpenEXR, pytest" numpy matplotlib 'OpenEXR>=3.3' pytest; then
  # ctest's Tools.ConvergenceHarness: a machine without PyPI skips (77) rather than fails.
  [ "${1:-}" = "--test" ] && { echo "convergence: cannot install the test's packages; skipped" >&2; exit 77; }
  exit 1
fi
tools_venv flip_evaluator flip-evaluator==1.7 \
  || echo "convergence: flip-evaluator not installed; the flip column will say n/a" >&2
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
