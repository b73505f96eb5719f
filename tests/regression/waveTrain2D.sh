#!/bin/bash
# The paddle's active absorption (issue 6, Eq. 16), shown where nothing else can absorb: a
# 6 s wave train (H = 0.06 m, T = 1.2 s) into the regularWaves2D flume cut to 6 m and ended by
# a wall, dx = 0.03 m, 25 s (checks/waveTrainCase.py). With absorption the paddle takes the
# returning train out: the RMS elevation left at x = 0.5-5.5 m over 20-25 s must be <= 25 % of
# the incident train's; without, the train keeps bouncing (>= 40 %). Measured: 0.110 and 0.518
# (h = 2.5 dx; with h = 2 dx 0.090 and 0.539). The dx 0.02 figures are from bin/validate
# absorptionContrast (docs/waves.md).
. "$(dirname "$0")/common.sh.inc"
run() {  # run NAME yes|no
  freshCase "waveTrain2D-$1" regularWaves2D
  $PY "$checks/waveTrainCase.py" --absorption "$2" --dx 0.03
  setupCase > log.setupCase
  OMP_NUM_THREADS=1 wcsphSolver > log.wcsphSolver 2>&1 || fail "$1: the solver failed: $(tail -5 log.wcsphSolver)"
}
run on yes &
run off no &
wait %1 || fail "absorption on: the run failed"
wait %2 || fail "absorption off: the run failed"
$PY "$checks/waveTrain.py" "$SPH_WORK/waveTrain2D-on/case" --max-residual 0.25 ||
  fail "with active absorption the train was not taken out"
$PY "$checks/waveTrain.py" "$SPH_WORK/waveTrain2D-off/case" --min-residual 0.4 ||
  fail "without active absorption the train should stay (the contrast)"
echo "waveTrain2D: OK"
