#!/usr/bin/env bash
# ctest Outputs.FullDisk: with the disk full before a write, during it, on its last buffer or at
# close (free space from 0 up to just short of what the outputs need), a render either succeeds
# with complete outputs or fails with a non-zero exit and an error, leaving the existing EXR and
# preview byte for byte as they were; never a temporary file left; for the EXR, the preview and
# --stats=FILE (a stats file that does not fit fails the run; its JSON is never cut short).
# Needs a small file system of its own: a tmpfs (mount needs root); exits 77 (skipped) otherwise.
#   tools/test_full_disk.sh --penumbra build/penumbra [--reader OTHER/penumbra]
set -uo pipefail
PENUMBRA="" READER=""  # READER: the penumbra whose `merge` checks EXRs (default: the one tested)
while [ $# -gt 0 ]; do case "$1" in --penumbra) PENUMBRA="$2"; shift 2 ;; --reader) READER="$2"; shift 2 ;;
  *) echo "unknown argument $1" >&2; exit 2 ;; esac; done
READER="${READER:-$PENUMBRA}"
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
WORK="$(mktemp -d)"
DISK="$WORK/disk"
mkdir -p "$DISK"
cleanup() { umount "$DISK" 2>/dev/null; rm -rf "$WORK"; }
trap cleanup EXIT
if ! mount -t tmpfs -o size=4m tmpfs "$DISK" 2>/dev/null; then
  echo "skipped: cannot mount a tmpfs here (needs root)"; exit 77
fi
SCENE="$ROOT/scenes/default.json"
ARGS=(--resolution 96x72 --spp 1 -q -t 2 --aovs depth,normal,albedo)
# The outputs as they are before each failing run: made by a run with room to spare.
"$PENUMBRA" "$SCENE" "${ARGS[@]}" -o "$DISK/out.exr" --preview "$DISK/p.png" || { echo "FAIL: the reference render failed"; exit 1; }
cp "$DISK/out.exr" "$WORK/old.exr"; cp "$DISK/p.png" "$WORK/old.png"
need=$(( $(stat -c %s "$DISK/out.exr") + $(stat -c %s "$DISK/p.png") ))
failures=0
free_bytes() { df -B1 --output=avail "$DISK" | tail -1; }
for leave in 0 512 4096 $(( need / 4 )) $(( need / 2 )) $(( need - 4096 )) $(( need - 1 )); do
  [ "$leave" -ge 0 ] || continue
  rm -f "$DISK/filler" "$DISK/stats.json"
  cp "$WORK/old.exr" "$DISK/out.exr"; cp "$WORK/old.png" "$DISK/p.png"
  # Fill the disk but for `leave` bytes (tmpfs counts whole pages, so the last part is a guess;
  # every point below `need` must fail the same way).
  avail=$(free_bytes)
  fill=$(( avail - leave ))
  [ "$fill" -gt 0 ] && head -c "$fill" /dev/zero > "$DISK/filler" 2>/dev/null
  for target in exr stats; do
    extra=()
    [ "$target" = stats ] && extra=(--stats="$DISK/stats.json")
    "$PENUMBRA" "$SCENE" "${ARGS[@]}" -o "$DISK/out.exr" --preview "$DISK/p.png" "${extra[@]}" 2> "$WORK/err.txt"
    status=$?
    if [ "$status" -eq 0 ]; then
      # A run that says it succeeded wrote complete files: the EXR reads back whole (penumbra
      # merge reads every pixel) and the PNG ends with its IEND chunk.
      if ! "$READER" merge "$DISK/out.exr" -o "$WORK/check.exr" -q 2>/dev/null ||
         [ "$(tail -c 8 "$DISK/p.png" | head -c 4)" != "IEND" ]; then
        echo "FAIL ($leave bytes free, $target): exit 0 but an output is damaged"; failures=$((failures + 1))
      fi
    elif ! cmp -s "$DISK/out.exr" "$WORK/old.exr" || ! cmp -s "$DISK/p.png" "$WORK/old.png"; then
      if [ "$target" = exr ]; then  # with --stats=FILE the images are committed before the stats
        echo "FAIL ($leave bytes free, $target): a failed run changed an existing output"; failures=$((failures + 1))
      fi
    fi
    if ls -A "$DISK" | grep -q '^\.penumbra-'; then
      echo "FAIL ($leave bytes free, $target): temporary files left: $(ls -A "$DISK" | grep '^\.penumbra-')"; failures=$((failures + 1))
    fi
    if [ "$target" = stats ] && [ "$status" -eq 0 ] && ! python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$DISK/stats.json" 2>/dev/null; then
      echo "FAIL ($leave bytes free, stats): exit 0 but the stats file is not complete JSON"; failures=$((failures + 1))
    fi
    grep -q "penumbra: error:" "$WORK/err.txt" || [ "$status" -eq 0 ] || { echo "FAIL ($leave bytes free, $target): no error message"; failures=$((failures + 1)); }
  done
done
[ "$failures" -eq 0 ] && echo "ok: every full-disk point failed cleanly" && exit 0
exit 1
