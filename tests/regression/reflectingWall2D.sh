#!/bin/bash
# Reflection analysis on a real reflection (issue 5): the regularWaves2D flume cut to 6 m,
# ending in the tank's vertical wall, no sponge; the reflection function object with three
# gauges at x = 5-5.6 m, analysed once the reflected wave is back: K_R >= 0.9 (Goda &
# Suzuki and Mansard & Funke). dx = 0.02 m (H/dx = 6), 16 s.
. "$(dirname "$0")/common.sh.inc"
freshCase reflectingWall2D regularWaves2D
setKey system/setupDict dx 0.02
setKey system/controlDict endTime 16
$PY - <<'P'
import re
s = open("system/setupDict").read()
s = s.replace("max     (12 0 0.8);", "max     (6 0 0.8);").replace("max     (12 0 0.5);", "max     (6 0 0.5);")
s = s.replace("max (12.1 0  1.5);", "max (6.1 0  1.5);")
open("system/setupDict", "w").write(s)
s = open("constant/waveProperties").read()
i = s.index("absorbingZones")
open("constant/waveProperties", "w").write(s[:i] + "absorbingZones {}\n")
s = open("system/controlDict").read()
s = s.replace("gauges          ((4 0) (4.25 0) (4.6 0));", "gauges          ((5 0) (5.25 0) (5.6 0));")
s = s.replace("window          (10 20);", "window          (11 16);")
s = re.sub(r"surfaceElevation\s*\{[^}]*\}", "", s, count=1)  # the flume's gauges reach past the wall
s = re.sub(r"probes\s*\{[^}]*\}", "", s, count=1)
open("system/controlDict", "w").write(s)
P
setupCase > log.setupCase
wcsphSolver > log.wcsphSolver 2>&1 || fail "the solver failed: $(tail -5 log.wcsphSolver)"
f=$(ls postProcessing/reflection/*/reflection.dat)
tail -1 "$f"
$PY - "$f" <<'P' || fail "a vertical wall should reflect nearly all (K_R >= 0.9)"
import sys
import numpy as np
r = np.loadtxt(sys.argv[1], comments="#", ndmin=2)[-1]
kr = r[5::3]
print("window %.1f-%.1f s: Hi %s, Hr %s, K_R %s" % (r[1], r[2], r[3::3], r[4::3], kr))
sys.exit(0 if np.all(kr >= 0.9) and np.all(kr <= 1.1) else 1)
P
echo "reflectingWall2D: OK"
