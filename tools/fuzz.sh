#!/usr/bin/env bash
# Fuzzing: builds the libFuzzer targets with Debian's clang under AddressSanitizer and
# UndefinedBehaviorSanitizer (build-fuzz/, PENUMBRA_FUZZ=ON; installs clang when missing) and runs
# each for SECONDS (default 60) from its seed corpus: tests/fuzz/corpus/<target>/ and, for the
# scene loader, scenes/*.json.
#   tools/fuzz.sh [SECONDS] [TARGET...]      targets: scene_json npy json_number obj ply
# Inputs that reach new code are kept in build-fuzz/corpus/<target>/ (not in the source tree); a
# finding (crash, sanitizer report, failed CHECK, a run over 10 s, or over 2 GiB) stops that
# target, its input is left in build-fuzz/findings/<target>/ and the script exits 1. To keep a
# finding as a regression test once it is fixed: copy it into tests/fuzz/corpus/<target>/ (the
# ctest Fuzz.Replay.<target> replays that folder with any compiler). Each run starts with empty
# findings folders. Exit status 0, 1 on a finding, 77 when clang cannot be installed.
# Prints one line per target: executions, new corpus inputs, findings.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
SECONDS_EACH="${1:-60}"
shift || true
BUILD="${PENUMBRA_FUZZ_BUILD_DIR:-$ROOT/build-fuzz}"

if ! command -v clang++ >/dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  echo "penumbra fuzz: installing clang" >&2
  sudo=(); [ "$(id -u)" -ne 0 ] && sudo=(sudo)
  if ! { "${sudo[@]}" apt-get update -qq &&
         DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev >&2; }; then
    echo "penumbra fuzz: clang and libFuzzer cannot be installed" >&2
    exit 77  # tools/test.sh: skipped, not failed
  fi
fi
if [ ! -f "$BUILD/build.ninja" ]; then
  CXX=clang++ cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DPENUMBRA_SANITIZE=address,undefined -DPENUMBRA_FUZZ=ON >&2
fi
TARGETS=("$@")
if [ ${#TARGETS[@]} -eq 0 ]; then  # as CMakeLists.txt lists them
  TARGETS=(scene_json npy json_number obj ply)
fi
build_targets=()
for t in "${TARGETS[@]}"; do build_targets+=("fuzz_$t"); done
cmake --build "$BUILD" --target "${build_targets[@]}" -- -j"$(nproc)" >&2

status=0
for t in "${TARGETS[@]}"; do
  corpus="$BUILD/corpus/$t" findings="$BUILD/findings/$t"
  rm -rf "$findings"  # this run's findings only: a kept input lives in tests/fuzz/corpus/
  mkdir -p "$corpus" "$findings"
  seeds=("$ROOT/tests/fuzz/corpus/$t")
  [ "$t" = scene_json ] && seeds+=("$ROOT/scenes")
  log="$BUILD/fuzz-$t.log"
  set +e
  ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:allocator_may_return_null=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    "$BUILD/fuzz_$t" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -artifact_prefix="$findings/" -print_final_stats=1 "$corpus" "${seeds[@]}" >"$log" 2>&1
  rc=$?
  set -e
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  found="$(find "$findings" -type f | wc -l)"
  echo "fuzz $t: ${execs:-?} executions in ${SECONDS_EACH} s, $(find "$corpus" -type f | wc -l) inputs in its corpus, $found findings (log: $log)"
  if [ "$rc" -ne 0 ] || [ "$found" -ne 0 ]; then
    status=1
    grep -m5 -E "ERROR|SUMMARY|CHECK failed|runtime error" "$log" >&2 || true
  fi
done
exit $status
