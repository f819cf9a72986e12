#!/usr/bin/env bash
# Shared by tools/render.sh and tools/test.sh: installs the Debian 12 packages Penumbra needs
# (only those missing), configures a build with Ninja and builds it — the targets given as
# arguments (e.g. penumbra), or everything. By default a Release build in build/;
# PENUMBRA_BUILD_DIR, PENUMBRA_BUILD_TYPE and PENUMBRA_SANITIZE (CMake's PENUMBRA_SANITIZE,
# e.g. address,undefined) choose another.
# Idempotent: with everything installed and built it does nothing but check, in seconds.
set -euo pipefail

PENUMBRA_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${PENUMBRA_BUILD_DIR:-$PENUMBRA_ROOT/build}"
BUILD_TYPE="${PENUMBRA_BUILD_TYPE:-Release}"
SANITIZE="${PENUMBRA_SANITIZE:-}"

PACKAGES=(
  cmake ninja-build g++ pkg-config
  libembree-dev libopenexr-dev libopencolorio-dev libpng-dev libjpeg62-turbo-dev libtbb-dev
  libopenimageio-dev openimageio-tools  # tests only: they read images back with OpenImageIO
  rapidjson-dev libcli11-dev libfmt-dev
  nlohmann-json3-dev  # tests only: they edit scene JSON
  python3-venv  # tests and tools: their Python venv .venv-tools/ (python3 -m venv needs it on Debian)
  libgtest-dev libgmock-dev libbenchmark-dev
)

install_missing_packages() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "penumbra setup: installing ${missing[*]}" >&2
  local sudo=()
  [ "$(id -u)" -ne 0 ] && sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
}

configure_and_build() {
  if [ ! -f "$BUILD_DIR/build.ninja" ]; then
    cmake -S "$PENUMBRA_ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE="$BUILD_TYPE" \
      -DPENUMBRA_SANITIZE="$SANITIZE" >&2
  fi
  local targets=()
  for t in "$@"; do targets+=(--target "$t"); done
  cmake --build "$BUILD_DIR" "${targets[@]}" -- -j"$(nproc)" >&2
}

install_missing_packages
configure_and_build "$@"
