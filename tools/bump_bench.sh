#!/usr/bin/env bash
# Builds bump_bench (tools/bench/bump/bump_bench.cpp) and runs it single-threaded, 5 repetitions
# interleaved, printing a markdown table of the median ns per bumped shading point with the
# pattern's analytic gradient and by central differences, and their ratio, on stdout; build and
# benchmark progress go to stderr. Extra arguments go to the benchmark. The timed run holds
# /tmp/penumbra-measure.lock (flock). PENUMBRA_BUILD_DIR picks the build folder (build/).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
source "$ROOT/tools/build_targets.sh"
build_targets bump_bench
RESULTS="$(mktemp --suffix=.json)"
trap 'rm -f "$RESULTS"' EXIT
flock /tmp/penumbra-measure.lock "$BUILD_DIR/bump_bench" --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true \
  --benchmark_report_aggregates_only=true --benchmark_out="$RESULTS" --benchmark_out_format=json "$@" >&2
python3 - "$RESULTS" <<'PY'
import json, sys
runs = [r for r in json.load(open(sys.argv[1]))["benchmarks"] if r.get("aggregate_name") == "median"]
ns = {tuple(r["run_name"].split("/")[1:]): r["ns_per_point"] for r in runs}
print("| pattern | gradient ns/point | central differences ns/point | differences / gradient |")
print("|---|---:|---:|---:|")
for pattern in dict.fromkeys(p for p, _ in ns):
    g, d = ns[(pattern, "gradient")], ns[(pattern, "differences")]
    print(f"| {pattern} | {g:.1f} | {d:.1f} | {d / g:.2f}× |")
PY
