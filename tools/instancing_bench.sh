#!/usr/bin/env bash
# Builds instancing_bench (tools/bench/instancing/instancing_bench.cpp) and prints its markdown
# table: Penumbra's instance sets against Embree's native instances at 10^4 and 10^6 copies
# (build seconds, resident bytes per instance, Mrays/s on one thread). Extra arguments go to
# the benchmark (--instances N ..., --rays N). PENUMBRA_BUILD_DIR picks the build folder (build/).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
source "$ROOT/tools/build_targets.sh"
build_targets instancing_bench
"$BUILD_DIR/instancing_bench" "$@"
