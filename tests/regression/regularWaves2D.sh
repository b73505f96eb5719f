#!/bin/bash
# Wave basin (issue 6), quick variant of tutorials/regularWaves2D: dx = 0.03 m (H/dx = 4),
# 14 s. The piston with active absorption makes the target Stokes wave, the sponge absorbs
# it: bounds are loose for this resolution (the full-resolution figures, H/dx = 10, are in
# docs/waves.md, from bin/validate regularWaves2D): mean height within 25 % of H and mean
# level within 6 % of H at x = 2-6 m, RMS misfit to Stokes 2nd order <= 15 % of H, reflection
# K_R <= 0.1 at x = 4-4.6 m, first-harmonic pressure and velocity amplitudes at x = 6 m within 35 %.
# Measured (laminar viscosity, the tutorial's default since session 4): heights -10 ... -20 % at
# x = 2-6 m, RMS 10.8 %, K_R 0.017, probes -21 ... -30 % (with artificial viscosity alpha 0.01:
# heights -13 ... -27 %).
. "$(dirname "$0")/common.sh.inc"
freshCase regularWaves2D regularWaves2D
setKey system/setupDict dx 0.03
setKey system/controlDict endTime 14
sed -i 's/window          (10 20);/window          (8 14);/' system/controlDict
setupCase > log.setupCase
wcsphSolver > log.wcsphSolver 2>&1 || fail "the solver failed: $(tail -5 log.wcsphSolver)"
grep -q "Wave maker paddle" log.wcsphSolver || fail "no wave maker"
grep -q "Sponge layer from x = 9 m" log.wcsphSolver || fail "no sponge layer"
[ -f 14/uniform/waveMakers ] || fail "no wave-maker state in the time folder"
$PY "$checks/regularWaves.py" . --xmax 6 --height-tol 0.25 --rms-tol 0.15 --drift-tol 0.06 --kr-tol 0.1 \
  --probe-tol 0.35 || fail "the waves are off Stokes theory beyond the quick variant's bounds"
echo "regularWaves2D: OK"
