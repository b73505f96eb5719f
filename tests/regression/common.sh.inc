# Shared set-up for the regression scripts (sourced): PATH, a fresh work folder, helpers.
set -euo pipefail
: "${SPH_BIN:?}" "${SPH_SOURCE_DIR:?}" "${SPH_WORK:?}"
export PATH="$SPH_BIN:$SPH_SOURCE_DIR/bin:$PATH"
export SPH_RUN_FUNCTIONS="$SPH_SOURCE_DIR/bin/RunFunctions"
checks="$SPH_SOURCE_DIR/tests/regression/checks"
PY=/usr/bin/python3  # Debian's python3 with python3-h5py and python3-matplotlib
fail() { echo "FAIL: $*"; exit 1; }
# freshCase NAME TUTORIAL: copies a tutorial to $SPH_WORK/NAME and enters it.
freshCase() {
  local work="$SPH_WORK/$1"
  rm -rf "$work"; mkdir -p "$work"
  cp -r "$SPH_SOURCE_DIR/tutorials/$2" "$work/case"
  cd "$work/case"
}
setKey() { sed -i "s|^$2 .*|$2 $3;|" "$1"; }  # setKey FILE KEY VALUE (top-level keys)
