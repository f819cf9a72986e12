#!/usr/bin/env bash
# What farm rendering costs here (tools/farm_bench.py): tools/farm.py's whole tiled render against
# one penumbra process with the same threads, penumbra merge's seconds per megapixel, and the
# start-up cost of one task (Dask task, plain process, Slurm array task where a private Slurm
# starts). Writes tools/reports/farm.md. Options go to farm_bench.py (--resolution, --spp, --tiles,
# --repeats, ...). Installs Dask into the tools venv and builds penumbra when missing.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/farm_venv.sh"
[ -x "$FARM_ROOT/build/penumbra" ] || "$FARM_ROOT/tools/setup.sh" penumbra
farm_venv "$FARM_DASK" || { echo "farm_bench: error: $FARM_VENV_ERROR" >&2; exit 1; }
exec "$FARM_PY" "$FARM_ROOT/tools/farm_bench.py" --command "tools/farm_bench.sh $*" "$@"
