#!/usr/bin/env bash
# Builds penumbra_bench (tools/bench/shapes_bench.cpp) and runs it single-threaded, 3 repetitions,
# printing a markdown table of the medians (ns/ray, silhouette error, bytes per shape) on stdout;
# build and benchmark progress go to stderr. Extra arguments go to the benchmark, e.g.
# tools/shapes_bench.sh --benchmark_filter=cone. PENUMBRA_BUILD_DIR picks the build folder (build/).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
source "$ROOT/tools/build_targets.sh"
build_targets penumbra_bench
RESULTS="$(mktemp --suffix=.json)"
trap 'rm -f "$RESULTS"' EXIT
"$BUILD_DIR/penumbra_bench" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_out="$RESULTS" --benchmark_out_format=json "$@" >&2
python3 "$ROOT/tools/bench_table.py" "$RESULTS"
