#!/usr/bin/env bash
# Builds integrator_bench (tools/bench/integrator/integrator_bench.cpp; its header says what is
# measured and how) and runs it on scenes/default.json, scenes/cones.json and scenes/analytic_wall.json
# (issue 13's analytic-heavy scene: user geometry before a large lit floor and wall): the full render
# (loadScene -> Accel -> renderImage) against bare Embree tracing the same ray workload, at 1 and
# 2 threads, and the 1 -> 2 thread speed-up. Defaults 320x240, 16 spp, 5 runs; extra arguments go
# to the benchmark (--resolution WxH, --spp N, --runs N). Prints the markdown tables on stdout and
# writes them with the command, machine, date and every run's times to tools/reports/integrator.md.
# The timed run holds /tmp/penumbra-measure.lock (flock), so it never overlaps another measurement
# on this machine; the build does not hold it. PENUMBRA_BUILD_DIR picks the build folder (build/).
# `tools/integrator_bench.sh --instructions` counts instructions instead (valgrind's callgrind,
# 160x120, 4 spp, one run): renderImage's against the bare pass's, noise-free on a loaded
# machine — a proxy for the time ratio (Embree's traversal retires fewer instructions per cycle
# than the shading code, so the time ratio comes out lower); writes
# tools/reports/integrator_instructions.md.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
source "$ROOT/tools/build_targets.sh"
REPORT="$ROOT/tools/reports/integrator.md"
LOCK=/tmp/penumbra-measure.lock
build_targets integrator_bench

cd "$ROOT"
SCENES=(scenes/default.json scenes/cones.json scenes/analytic_wall.json)
if [ "${1:-}" = "--instructions" ]; then
  OUT="$ROOT/tools/reports/integrator_instructions.md"
  CG="$(mktemp)"
  trap 'rm -f "$CG"' EXIT
  {
    echo "# Integrator against bare Embree, in instructions"
    echo
    echo "Command: \`tools/integrator_bench.sh --instructions\`, $(date -u '+%Y-%m-%d %H:%M UTC'), commit $(git -C "$ROOT" rev-parse --short HEAD)."
    echo "valgrind callgrind over \`integrator_bench --resolution 160x120 --spp 4 --runs 1\` (a warm-up and one run at"
    echo "1 and 2 threads); inclusive instructions of renderImage and of the bare pass (bareRender)."
    echo
    echo "| scene | integrator Ir | bare Embree Ir | ratio |"
    echo "|---|---:|---:|---:|"
    for scene in "${SCENES[@]}"; do
      valgrind --tool=callgrind --callgrind-out-file="$CG" "$BUILD_DIR/integrator_bench" --resolution 160x120 --spp 4 \
        --runs 1 "$scene" >/dev/null 2>&1
      # awk reads to the end (no early exit that would break the pipe under pipefail).
      inclusive() { callgrind_annotate --inclusive=yes "$CG" 2>/dev/null | awk -v f="$1" '!n && index($0, f) { gsub(",", "", $1); print $1; n = 1 }'; }
      integrator="$(inclusive 'penumbra::renderImage(')" bare="$(inclusive 'bareRender(')"
      echo "| $scene | $integrator | $bare | $(awk -v a="$integrator" -v b="$bare" 'BEGIN { printf "%.3f×", a / b }') |"
    done
  } > "$OUT"
  cat "$OUT"
  exit 0
fi
LOG="$(mktemp)" TABLES_FILE="$(mktemp)"
trap 'rm -f "$LOG" "$TABLES_FILE"' EXIT
LOAD_BEFORE="$(cut -d' ' -f1-3 /proc/loadavg)"
echo "waiting for $LOCK, then measuring (a minute or two)..." >&2
# stdout (the tables) to a file, stderr (every run) to the terminal and the log.
flock "$LOCK" "$BUILD_DIR/integrator_bench" "$@" "${SCENES[@]}" 2>&1 >"$TABLES_FILE" |
  tee "$LOG" >&2
TABLES="$(cat "$TABLES_FILE")"
echo "$TABLES"

CPU="$(lscpu | sed -n 's/^Model name: *//p' | head -1)"
PER_CORE="$(lscpu | sed -n 's/^Thread(s) per core: *//p' | head -1)"
HYPERVISOR="$(lscpu | sed -n 's/^Hypervisor vendor: *//p' | head -1)"
VERSIONS="$(dpkg-query -W -f='${Package} ${Version}, ' libembree3-3 libtbb12 2>/dev/null | sed 's/, $//' || true)"
COMMIT="$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)"
git -C "$ROOT" diff --quiet HEAD 2>/dev/null || COMMIT="$COMMIT + local changes"
{
  echo "# Integrator against bare Embree, and thread scaling"
  echo
  echo "Command: \`tools/integrator_bench.sh${*:+ $*}\` (build folder \`${BUILD_DIR#"$ROOT"/}\`), $(date -u '+%Y-%m-%d %H:%M UTC'), commit $COMMIT."
  echo "Machine: $(nproc) CPUs (nproc), $CPU, ${PER_CORE:-?} thread(s) per core${HYPERVISOR:+, under $HYPERVISOR}; ${VERSIONS:-versions unknown}."
  echo "Load average before the run: $LOAD_BEFORE. Timed under \`flock $LOCK\`."
  echo
  echo "Targets: the integrator within 1.5× of bare Embree tracing the same rays; 1 → 2 threads ≥ 1.9×."
  echo "The bare pass is bare Embree calls (rtcIntersect1 camera rays, rtcOccluded1/4/8/16 shadow rays as"
  echo "Accel::occluded packs them) on an Embree scene built from the same RenderScene, over the same tiles"
  echo "and threads. It replicates the integrator's ray *workload* — the same camera samples, the same"
  echo "number of shadow rays per light at the same hits (the ray counts below must agree within a few %) —"
  echo "not its exact rays (its own light points are Sobol', ours 4×4 jittered). The bare pass also pays"
  echo "for making its rays (camera ray, jitter hashes), so the ratio errs in the integrator's favour."
  echo "\"ratio\" and \"speed-up\" are medians of per-run ratios of back-to-back measurements; \"of fastest"
  echo "runs\" divides each series' fastest run (the least disturbed on a shared machine). \"own cores\" is"
  echo "this process's CPU time / wall time; \"other + stolen\" what other processes and the hypervisor"
  echo "took meanwhile (/proc/stat). Noise that neither shows (the host's other tenants) remains: single"
  echo "runs vary by up to ~20 %. Whether the 2 vCPUs are 2 physical cores cannot be seen from inside the VM."
  echo "Thread counts are set with tbb::global_control, the same mechanism \`penumbra -t N\` uses (its"
  echo "ThreadLimit in core/parallel.cpp constructs the global_control in place, so the limit holds)."
  echo
  echo "$TABLES"
  echo
  echo "<details><summary>Every run</summary>"
  echo
  echo '```'
  cat "$LOG"
  echo '```'
  echo "</details>"
} > "$REPORT"
echo "wrote ${REPORT#"$ROOT"/}" >&2
