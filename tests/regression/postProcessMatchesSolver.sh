#!/bin/bash
# postProcess runs the solver's function objects on saved time folders with the same code:
# its water levels and probe pressures at a written time equal what the solver wrote for
# that time during the run; an unknown -func lists the valid ones.
. "$(dirname "$0")/common.sh.inc"
freshCase postProcessMatchesSolver damBreak3D
setKey system/setupDict dx 0.05
setKey system/controlDict endTime 0.5
setKey system/controlDict writeInterval 0.25
setupCase > log.setupCase
wcsphSolver > log.wcsphSolver 2>&1 || fail "solver failed"
mv postProcessing solverPostProcessing
postProcess -func waterLevel -func obstaclePressure -time 0.25:0.5 > log.postProcess 2>&1 || fail "postProcess failed: $(tail -3 log.postProcess)"
rc=0; postProcess -func nothing -latestTime > log.bad 2>&1 || rc=$?
[ $rc -ne 0 ] && grep -q "valid: waterLevel obstaclePressure" log.bad || fail "unknown -func: $(cat log.bad)"
$PY - <<'P'
import sys
import numpy as np
for sub, f in [("waterLevel", "surfaceElevation.dat"), ("obstaclePressure", "p.dat")]:
    run = np.loadtxt(f"solverPostProcessing/{sub}/0/{f}", comments="#")
    post = np.loadtxt(f"postProcessing/{sub}/0.25/{f}", comments="#", ndmin=2)
    assert len(post) == 2, f"{sub}: {len(post)} rows, expected 2 (0.25, 0.5)"
    for row in post:
        k = np.argmin(np.abs(run[:, 0] - row[0]))
        if abs(run[k, 0] - row[0]) > 1e-9:
            sys.exit(f"FAIL: {sub}: the solver wrote no row at t = {row[0]}")
        if not np.allclose(run[k, 1:], row[1:], rtol=1e-9, atol=1e-9):
            sys.exit(f"FAIL: {sub} at t = {row[0]}: solver {run[k, 1:]} postProcess {row[1:]}")
    print(f"{sub}: postProcess equals the solver's rows at t = {post[:, 0]}")
P
echo "postProcessMatchesSolver: OK"
