#!/usr/bin/env bash
# Quick start, part two: installs what is missing, builds, and runs every test with ctest — in
# the Release build (build/), then again in a Debug build with AddressSanitizer,
# UndefinedBehaviorSanitizer and the hot paths' DCHECKs (build-sanitize/; every test but the
# Mitsuba agreement, which tests numbers, not memory, the speed-against-error harness's Python
# tests (no C++ of ours), and the farm's Dask and Slurm runs, which
# test the engines around penumbra, not its memory); then threaded tests under ThreadSanitizer
# (build-tsan/, RelWithDebInfo; TSAN_TESTS below says which); then each libFuzzer target for
# PENUMBRA_FUZZ_SECONDS (default 20; 0 skips) from its corpus (tools/fuzz.sh, build-fuzz/; skipped with a message where
# Debian's clang cannot be installed). A finding in any pass fails the run. Extra arguments go to
# the first two ctest runs (e.g. -R Parser). PENUMBRA_SANITIZED_TESTS=0 skips every pass after
# the first.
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
  ctest --output-on-failure -j"$(nproc)" -E 'MitsubaAgreement|Farm\.(dask|slurm)|Tools\.ConvergenceHarness' "$@"

# ThreadSanitizer: by default the JSON loader's second thread (JsonReader.*, std::thread, all of
# it our instrumented code; only scene_tests is built). PENUMBRA_TSAN_TESTS=REGEX runs other
# ctests and builds render_tests and penumbra too, e.g. '^(Determinism|Scheduler|Checkpoint|
# Interrupt)\.' for the tile-parallel renderer: not clean yet, since Debian's libtbb is not
# built with TSan and its task hand-over is invisible to it (tools/tsan.supp, and
# tools/reports/reliability.md "Sanitizers").
TSAN_TESTS="${PENUMBRA_TSAN_TESTS:-^JsonReader\.}"
tsan_targets=(scene_tests)
[ -n "${PENUMBRA_TSAN_TESTS:-}" ] && tsan_targets+=(render_tests penumbra)
echo "penumbra test: $TSAN_TESTS under ThreadSanitizer, RelWithDebInfo" >&2
PENUMBRA_BUILD_DIR="$ROOT/build-tsan" PENUMBRA_BUILD_TYPE=RelWithDebInfo PENUMBRA_SANITIZE=thread \
  "$ROOT/tools/setup.sh" "${tsan_targets[@]}"
cd "$ROOT/build-tsan"
TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$ROOT/tools/tsan.supp" \
  ctest --output-on-failure -j"$(nproc)" -R "$TSAN_TESTS"

fuzz_seconds="${PENUMBRA_FUZZ_SECONDS:-20}"
[ "$fuzz_seconds" = 0 ] && exit 0
echo "penumbra test: each fuzz target for $fuzz_seconds s (clang, ASan + UBSan)" >&2
set +e
"$ROOT/tools/fuzz.sh" "$fuzz_seconds"
rc=$?
set -e
if [ "$rc" -eq 77 ]; then
  echo "penumbra test: fuzzing skipped: Debian's clang and libFuzzer cannot be installed here" >&2
  exit 0
fi
exit "$rc"
