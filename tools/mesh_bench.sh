#!/usr/bin/env bash
# Mesh load times: Penumbra's PLY and OBJ readers against tinyobjloader (as the former OBJ loader
# used it), assimp and `cat FILE > /dev/null`, on a generated mesh of 10^7 triangles (binary PLY
# and OBJ in /tmp); interleaved rounds, medians (tools/mesh_bench.py). Needs a Release build in
# ./build (tools/setup.sh), libtinyobjloader-dev and libassimp-dev (for this comparison only: no
# dependency of the renderer), numpy (.venv-tools/ or python3).
#   tools/mesh_bench.sh [--triangles N] [--rounds R]      results: tools/reports/meshes.md
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="$ROOT/build"
BIN="$BUILD/mesh_load"
PYTHON="$ROOT/.venv-tools/bin/python"
[ -x "$PYTHON" ] || PYTHON=python3
ninja -C "$BUILD" -j2 penumbra_scene >/dev/null
# The include roots and flags of the CMake build's scene module; its archives and their
# dependencies, grouped so that the linker resolves them in any order.
c++ -O3 -DNDEBUG -std=c++17 -fno-math-errno $(printf -- "-I$BUILD/include/%s " core math geometry scene) \
  "$ROOT/tools/bench/meshes/mesh_load.cpp" -o "$BIN" \
  -Wl,--start-group "$BUILD"/libpenumbra_*.a -Wl,--end-group -ltinyobjloader -lassimp -ltbb
"$PYTHON" "$ROOT/tools/mesh_bench.py" --mesh-load "$BIN" --dir /tmp/penumbra_mesh_bench "$@"
