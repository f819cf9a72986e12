# Sourced by tools/farm.sh and the farm tests: farm_venv PACKAGE... makes sure the tools venv
# (.venv-tools/, shared with the other Python tools) can import them, installing from PyPI what
# is missing (a lock keeps two tools from building the venv at once). Sets FARM_PY to its
# python; on failure returns 1 with the reason in FARM_VENV_ERROR.
FARM_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
FARM_VENV="$FARM_ROOT/.venv-tools"
FARM_PY="$FARM_VENV/bin/python"

# pip name → import name
farm_import_name() {
  case "$1" in
    distributed*) echo distributed ;;
    OpenEXR*) echo OpenEXR ;;
    *) echo "${1%%[<>=]*}" ;;
  esac
}

farm_venv() {
  local imports=() p log
  for p in "$@"; do imports+=("import $(farm_import_name "$p")"); done
  local check
  check="$(IFS=';'; echo "${imports[*]}")"
  [ -x "$FARM_PY" ] && "$FARM_PY" -c "$check" 2>/dev/null && return 0
  log="$(mktemp)"
  mkdir -p "$FARM_VENV"
  if ! flock "$FARM_VENV" bash -c '[ -x "$1/bin/python" ] || python3 -m venv "$1"' _ "$FARM_VENV" >"$log" 2>&1; then
    FARM_VENV_ERROR="cannot create $FARM_VENV: $(tail -n 1 "$log")"; rm -f "$log"; return 1
  fi
  echo "farm: installing $* into $FARM_VENV" >&2
  if ! flock "$FARM_VENV" "$FARM_VENV/bin/pip" install -q --disable-pip-version-check "$@" >"$log" 2>&1; then
    FARM_VENV_ERROR="pip install $* failed: $(tail -n 1 "$log")"; rm -f "$log"; return 1
  fi
  if ! "$FARM_PY" -c "$check" >"$log" 2>&1; then
    FARM_VENV_ERROR="installed, but: $(tail -n 1 "$log")"; rm -f "$log"; return 1
  fi
  rm -f "$log"
}

FARM_DASK="distributed>=2024.1"
