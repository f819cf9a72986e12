#!/usr/bin/env bash
# Builds penumbra and integrator_bench, sets up numpy in .venv-tools, generates the large scenes
# once (tools/generate_scene.py, into /tmp/penumbra-large-scenes unless --data DIR) and runs
# tools/large_scene_bench.py (its docstring says what is measured), which writes
# tools/reports/large_scenes.md. Needs ~3 GB of disk for all sizes (the XL JSON is 1.2 GB) and
# ~15 minutes on 2 cores. Arguments go to the Python driver, e.g. --sizes M L --runs 3.
# PENUMBRA_BUILD_DIR picks the build folder (build/).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
source "$ROOT/tools/build_targets.sh"
source "$ROOT/tools/venv.sh"
build_targets penumbra integrator_bench
tools_venv numpy numpy
exec "$VENV/bin/python" "$ROOT/tools/large_scene_bench.py" --penumbra "$BUILD_DIR/penumbra" \
  --integrator-bench "$BUILD_DIR/integrator_bench" "$@"
