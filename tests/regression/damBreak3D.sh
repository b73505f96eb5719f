#!/bin/bash
# Issue 3: SPHERIC Test 2 (3D dam break on a box) at a coarse dx = 0.05: runs to 2 s without
# blow-up, the water-height gauges and pressure probes write their files, no fluid particle
# goes through a wall: none beyond the outer boundary layer (1.5 dx outside the inner faces);
# the few that enter the boundary layers during the impacts are counted and printed.
# (The figures against the experiment: bin/validate spheric.)
. "$(dirname "$0")/common.sh.inc"
freshCase damBreak3D damBreak3D
setKey system/setupDict dx 0.05
setKey system/controlDict writeInterval 0.5
./Allrun
$PY "$checks/spheric.py" . --end 2
for f in postProcessing/waterLevel/0/surfaceElevation.dat postProcessing/obstaclePressure/0/p.dat; do
  [ -s "$f" ] || fail "missing $f"
done
$PY - <<'P'
import os, sys
sys.path.insert(0, os.environ["SPH_SOURCE_DIR"] + "/tests/regression/checks")
import numpy as np, particles
bad = 0
for t in particles.times("."):
    d = particles.read(".", t)
    x, y, z = d["position"][d["type"] == 0].T
    dx = float(d["attrs"]["dx"])
    def outside(m):
        return int(((x < -m) | (x > 3.22 + m) | (y < -m) | (y > 1 + m) | (z < -m)).sum())
    inLayers, through = outside(0), outside(1.5 * dx)
    bad += through
    print(f"t = {t}: {len(x)} fluid particles, {inLayers} inside the boundary layers, {through} through a wall")
sys.exit(1 if bad else 0)
P
echo "damBreak3D: OK"
