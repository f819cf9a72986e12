#!/usr/bin/env bash
# Run by tools/test.sh before ctest: installs what the farm tests need — Dask (PyPI distributed,
# with numpy and OpenEXR for the image checks) into .venv-tools/, and Debian's slurm-wlm and
# munge for the private Slurm — so that on a fresh machine no install runs inside a test's
# timeout or beside the parallel tests. Never fails the run: what cannot be installed here makes
# its test skip (exit 77) with the reason, which this prints too. tests/farm/run.sh checks (and
# installs) the same, for ctest runs without tools/test.sh.
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../../tools/farm_venv.sh"
farm_venv "$FARM_DASK" numpy "OpenEXR>=3.3,<4" ||
  echo "penumbra test: Farm.dask will skip: $FARM_VENV_ERROR" >&2
python3 - "$FARM_ROOT/tools" <<'PY' || echo "penumbra test: Farm.slurm will skip (above)" >&2
import sys
sys.path.insert(0, sys.argv[1])
from penumbra_farm.local_slurm import Unavailable, ensure_installed
try:
    ensure_installed()
except Unavailable as e:
    sys.exit(f"penumbra test: {e}")
PY
exit 0
