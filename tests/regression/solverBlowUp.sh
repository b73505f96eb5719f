#!/bin/bash
# A blow-up (here: a speed of sound far too low, so the density leaves its bounds) stops the
# run with a message naming the particle id, its position and the step, after writing the
# last good state; a non-zero exit.
. "$(dirname "$0")/common.sh.inc"
freshCase solverBlowUp damBreak2D
setKey system/setupDict dx 0.05
setKey system/controlDict endTime 1
setKey system/controlDict maxDeltaT 1e-3
setupCase > log.setupCase
setKey constant/sphProperties coefSound 0.3  # after set-up: the initial state is sane
rc=0; wcsphSolver > log.wcsphSolver 2>&1 || rc=$?
[ $rc -ne 0 ] || fail "the solver did not fail"
grep -Eq "Particle blow-up at step [0-9]+ .*particle id [0-9]+ at \(" log.wcsphSolver || fail "no blow-up message: $(tail -5 log.wcsphSolver)"
t=$(sed -n 's/^Writing time = //p' log.wcsphSolver | tail -1)
[ -n "$t" ] && [ -f "$t/particles.h5" ] || fail "the last good state was not written"
$PY - "$t" <<'P'
import sys, os
sys.path.insert(0, os.environ["SPH_SOURCE_DIR"] + "/tests/regression/checks")
import numpy as np, particles
d = particles.read(".", sys.argv[1])
rho = d["density"]
assert np.all(np.isfinite(d["position"])) and np.all(np.isfinite(rho)), "non-finite values written"
assert rho.min() >= 500 and rho.max() <= 1500, f"written state out of bounds {rho.min()} {rho.max()}"
print(f"last good state at t = {sys.argv[1]}: finite, density in [{rho.min():.1f}, {rho.max():.1f}]")
P
echo "solverBlowUp: OK"
