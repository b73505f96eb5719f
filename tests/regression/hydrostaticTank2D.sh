#!/bin/bash
# Issue 3: still water, depth/dx = 40, 5 s: bottom pressure within 2 % of rho0 g depth,
# pressure-profile RMS error <= 2 %, max speed <= 0.5 % of sqrt(g depth), no particle out.
. "$(dirname "$0")/common.sh.inc"
freshCase hydrostaticTank2D hydrostaticTank2D
./Allrun
$PY "$checks/hydrostatic.py" . 0.4 --xmax 1 --tol-bottom 0.02 --tol-rms 0.02 --tol-speed 0.005
grep -q "ns per particle per step" log.wcsphSolver || fail "no end-of-run report"
# Issue 5's criterion for the forces function object: the right wall's load at 5 s within 2 %
# of rho0 g d^2/2, its moment about the bed within 3 % of rho0 g d^3/6 (per metre of width).
$PY - <<'P'
import sys
import numpy as np
f = np.loadtxt("postProcessing/rightWall/0/force.dat", comments="#")[-1]
m = np.loadtxt("postProcessing/rightWall/0/moment.dat", comments="#")[-1]
F, M = 1000 * 9.81 * 0.4**2 / 2, 1000 * 9.81 * 0.4**3 / 6
ef, em = f[1] / F - 1, m[2] / M - 1
print(f"right wall at t = {f[0]:g}: Fx = {f[1]:.2f} N/m ({100 * ef:+.2f} %), My = {m[2]:.2f} N m/m ({100 * em:+.2f} %)")
sys.exit(0 if abs(ef) <= 0.02 and abs(em) <= 0.03 else 1)
P
echo "hydrostaticTank2D: OK"
