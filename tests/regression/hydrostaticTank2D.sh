#!/bin/bash
# Issue 3: still water, depth/dx = 40, 5 s: bottom pressure within 2 % of rho0 g depth,
# pressure-profile RMS error <= 2 %, max speed <= 0.5 % of sqrt(g depth), no particle out.
. "$(dirname "$0")/common.sh.inc"
freshCase hydrostaticTank2D hydrostaticTank2D
./Allrun
$PY "$checks/hydrostatic.py" . 0.4 --xmax 1 --tol-bottom 0.02 --tol-rms 0.02 --tol-speed 0.005
grep -q "ns per particle per step" log.wcsphSolver || fail "no end-of-run report"
echo "hydrostaticTank2D: OK"
