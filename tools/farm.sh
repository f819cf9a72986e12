#!/usr/bin/env bash
# Farm rendering (tools/farm.py; --help for its options): a scene or a frame range as tiles and
# spp parts on a Dask cluster (--scheduler tcp://host:8786, or a local cluster of --workers) or
# as a Slurm job array (--slurm), merged by penumbra merge. Installs Dask (PyPI distributed) into
# the tools venv .venv-tools/ first when it is missing, and builds penumbra when it is missing.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/farm_venv.sh"
[ -x "$FARM_ROOT/build/penumbra" ] || "$FARM_ROOT/tools/setup.sh" penumbra
farm_venv "$FARM_DASK" || { echo "farm: error: $FARM_VENV_ERROR" >&2; exit 1; }
exec "$FARM_PY" "$FARM_ROOT/tools/farm.py" "$@"
