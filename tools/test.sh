#!/usr/bin/env bash
# Quick start, part two: installs what is missing, builds, and runs every test with ctest — in
# the Release build (build/), then again in a Debug build with AddressSanitizer,
# UndefinedBehaviorSanitizer and the hot paths' DCHECKs (build-sanitize/; every test but the
# Mitsuba agreement, which tests numbers, not memory, and the farm's Dask and Slurm runs, which
# test the engines around penumbra, not its memory). Extra arguments go to both ctest runs
# (e.g. -R Parser). PENUMBRA_SANITIZED_TESTS=0 skips the second pass.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
"$ROOT/tools/setup.sh"
"$ROOT/tests/farm/prepare.sh"  # Dask into .venv-tools/, slurm-wlm and munge: before any test's timeout
cd "$ROOT/build"
ctest --output-on-failure -j"$(nproc)" "$@"
[ "${PENUMBRA_SANITIZED_TESTS:-1}" = 0 ] && exit 0
echo "penumbra test: the same tests under AddressSanitizer + UndefinedBehaviorSanitizer, Debug, DCHECKs on" >&2
PENUMBRA_BUILD_DIR="$ROOT/build-sanitize" PENUMBRA_BUILD_TYPE=Debug PENUMBRA_SANITIZE=address,undefined \
  "$ROOT/tools/setup.sh"
cd "$ROOT/build-sanitize"
ASAN_OPTIONS="abort_on_error=1:detect_leaks=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
  ctest --output-on-failure -j"$(nproc)" -E 'MitsubaAgreement|Farm\.(dask|slurm)' "$@"
