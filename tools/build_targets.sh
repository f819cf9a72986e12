# Sourced by the benchmark and report scripts (after they set ROOT): BUILD_DIR is
# PENUMBRA_BUILD_DIR or build/, and `build_targets T...` configures it as a Release Ninja build
# if it is not yet one and builds just those targets, with progress on stderr so that a script's
# stdout stays its table.
BUILD_DIR="${PENUMBRA_BUILD_DIR:-$ROOT/build}"
build_targets() {
  if [ ! -f "$BUILD_DIR/build.ninja" ]; then
    cmake -S "$ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release >&2
  fi
  cmake --build "$BUILD_DIR" --target "$@" >&2
}
