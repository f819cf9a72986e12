#!/usr/bin/env bash
# Quick start, part one: installs what is missing, builds, and renders scenes/default.json to
# out/default.exr (scene-linear, with AOVs) and out/default.png (sRGB preview).
# Extra arguments go to penumbra, e.g. tools/render.sh --spp 64 -t 2.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
"$ROOT/tools/setup.sh" penumbra
cd "$ROOT"
./build/penumbra scenes/default.json "$@"
echo "Wrote $ROOT/out/default.exr and $ROOT/out/default.png"
