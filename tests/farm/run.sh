#!/usr/bin/env bash
# ctest's entry to the farm tests: tests/farm/run.sh dask|slurm [--penumbra BIN]. Installs what
# the test imports (Dask, numpy, OpenEXR) into the tools venv, or skips (exit 77) saying why.
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../../tools/farm_venv.sh"
test="$1"; shift
farm_venv "$FARM_DASK" numpy "OpenEXR>=3.3,<4" || { echo "SKIP: $FARM_VENV_ERROR" >&2; exit 77; }
exec "$FARM_PY" "$FARM_ROOT/tests/farm/${test}_test.py" "$@"
