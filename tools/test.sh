#!/usr/bin/env bash
# Quick start, part two: installs what is missing, builds, and runs every test with ctest.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
"$ROOT/tools/setup.sh"
cd "$ROOT/build"
ctest --output-on-failure -j"$(nproc)" "$@"
