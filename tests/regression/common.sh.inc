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
# slabRun N STEPS BASE TIME: in the current case (a copy of BASE's set-up), N slabs along x
# decomposed, run under mpirun, reconstructed; fails unless the run took the serial STEPS steps
# and BASE/TIME/particles.h5 matches TIME/particles.h5 to 1e-6 (compareParticles.py).
slabRun() {
  local n=$1 steps=$2 base=$3 time=$4
  printf 'FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\nnumberOfSubdomains %d;\nmethod slab;\n' "$n" > system/decomposeParDict
  decomposeCase > log.decomposeCase 2>&1 || fail "decomposeCase ($n): $(tail -3 log.decomposeCase)"
  timeout 300 mpirun --oversubscribe -np "$n" wcsphSolver -parallel > log.wcsphSolver 2>&1 ||
    fail "$n processes: $(tail -5 log.wcsphSolver)"
  grep -q "$steps steps" log.wcsphSolver || fail "$n processes took other steps than the serial $steps"
  reconstructCase > log.reconstructCase 2>&1 || fail "reconstructCase failed"
  echo "== $n processes, $steps steps"
  $PY "$checks/compareParticles.py" --tol 1e-6 "$base/$time/particles.h5" "$time/particles.h5" ||
    fail "$n processes differ from the serial run"
}
