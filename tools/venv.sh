# Sourced by the tool scripts: tools_venv "IMPORTS" PACKAGE... makes sure .venv-tools/ (shared by
# every tool; created with python3 -m venv) can `import IMPORTS` (comma-separated module names),
# pip-installing PACKAGE... when it cannot. The lock keeps two tools from building it at once.
# Returns non-zero when the venv or a package cannot be set up. Sets VENV.
VENV="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/.venv-tools"
tools_venv() {
  local imports="$1"
  shift
  "$VENV/bin/python" -c "import $imports" 2>/dev/null && return 0
  mkdir -p "$VENV"
  flock "$VENV" bash -c '[ -x "$1/bin/python" ] || python3 -m venv "$1"' _ "$VENV" &&
    flock "$VENV" "$VENV/bin/pip" install -q --disable-pip-version-check "$@" >&2
}
