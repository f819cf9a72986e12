# Sourced by tools/compare_mitsuba.sh and tools/convergence.sh (not run on its own).
# setup_llvm: Mitsuba's LLVM variants need LLVM >= 16 (Debian 12 ships 15 by default): install
# libllvm19 when possible and point Dr.Jit at it (DRJIT_LIBLLVM_PATH). Failure is not fatal:
# scalar_rgb still works.
setup_llvm() {
  if ! dpkg-query -W -f='${Status}' libllvm19 2>/dev/null | grep -q "install ok installed"; then
    local sudo=()
    [ "$(id -u)" -ne 0 ] && sudo=(sudo -n)
    { "${sudo[@]}" apt-get install -y -qq --no-install-recommends libllvm19 ||
      { "${sudo[@]}" apt-get update -qq && "${sudo[@]}" apt-get install -y -qq --no-install-recommends libllvm19; }
    } >/dev/null 2>&1 || echo "$(basename "$0" .sh): could not install libllvm19 (llvm_ad_rgb may not run)" >&2
  fi
  if [ -z "${DRJIT_LIBLLVM_PATH:-}" ]; then
    local lib
    lib="$(ls /usr/lib/*/libLLVM.so.19* /usr/lib/*/libLLVM-19.so* 2>/dev/null | head -n 1 || true)"
    [ -n "$lib" ] && export DRJIT_LIBLLVM_PATH="$lib"
  fi
  return 0
}
