#!/bin/bash
# The fluid column beside a vertical wall (docs/departures.md, densityFromPressure): a standing wave of
# amplitude 5 cm (standingWave2D's, k = pi, d = 0.5 m) in a channel 0.3 m wide with side walls,
# dx 0.05, two periods. With the paper's modified DBC the wall particles' own density keeps
# the compression of the water that rose past them, and the column next to each wall is held
# (amplitude about half the centre's); with densityFromPressure yes it moves with the rest:
# its amplitude within 15 % of the centre column's, and the centre's within 20 % of 5 cm; so it
# does with ghostNodeDBC walls and laminar viscosity.
. "$(dirname "$0")/common.sh.inc"
run() {  # NAME [sed on sphProperties]
  freshCase "wallColumn3D/$1" standingWave2D
  local f=system/setupDict
  sed -i "s/^dimension .*/dimension   3;/; s/^dx .*/dx          0.05;/" $f
  sed -i 's/    min (0 0 -0.1);/    min (0 -0.1 -0.1);/; s/    max (2 0  1.5);/    max (2 0.4  1.5);/' $f
  sed -i 's/        max     (2 0 1);/        max     (2 0.3 1);/' $f
  sed -i 's/        points  ((0.000000 0 0.000000)/        yRange  (0 0.3);\n        points  ((0.000000 0 0.000000)/' $f
  setKey system/controlDict writeInterval 0.05
  [ -z "${2:-}" ] || sed -i "$2" constant/sphProperties
  setupCase > log.setupCase || fail "$1: setupCase: $(tail -3 log.setupCase)"
  wcsphSolver > log.wcsphSolver 2>&1 || fail "$1: solver: $(tail -3 log.wcsphSolver)"
  $PY - . <<'P'
import os, sys
import numpy as np
sys.path.insert(0, os.environ["checks"])
import particles
dx, ny = 0.05, 6
top = []  # per folder: the highest fluid particle of each dx-wide column across y at x = 0.9-1.1 m
for t in particles.times(sys.argv[1]):
    d = particles.read(sys.argv[1], t)
    p = d["position"][(d["type"] == 0) & (np.abs(d["position"][:, 0] - 1.0) < 0.1)]
    z = np.full(ny, -1.0)
    np.maximum.at(z, np.clip((p[:, 1] / dx).astype(int), 0, ny - 1), p[:, 2])
    top.append(z)
a = 0.5 * np.ptp(np.array(top), axis=0)
wall, centre = 0.5 * (a[0] + a[-1]), a[ny // 2]
open("amplitudes.txt", "w").write("%.5f %.5f\n" % (wall, centre))
print("  amplitude of the wall columns %.4f m, centre column %.4f m (ratio %.2f)" % (wall, centre, wall / centre))
P
}
export checks
run paper
read -r wallP centreP < amplitudes.txt
run densityFromPressure 's/    beta        0.7;/    beta        0.7;\n    densityFromPressure yes;/'
read -r wallD centreD < amplitudes.txt
# Ghost-node walls (docs/boundaries.md) with the laminar term instead of the artificial viscosity
# (whose wall pairs drag the column: 0.73 of the centre with it, session 19).
run ghostNodeLaminar 's/^\(    type  *\)modifiedDBC;/\1ghostNodeDBC;/; /^    beta  *0.7;/d; s/type        artificial;/type        laminar;/'
read -r wallG centreG < amplitudes.txt
$PY -c "
import sys
wp, cp, wd, cd, wg, cg = map(float, sys.argv[1:])
ok = wd >= 0.85 * cd and abs(cd / 0.05 - 1) <= 0.2
okG = wg >= 0.85 * cg and abs(cg / 0.05 - 1) <= 0.2
print('wallColumn3D: paper %.2f of the centre (held), densityFromPressure %.2f, ghostNodeDBC (laminar) %.2f; centre %.4f and %.4f m against 0.05' % (wp / cp, wd / cd, wg / cg, cd, cg))
if wp >= 0.8 * cp: print('  note: the paper setting no longer holds the wall column')
sys.exit(0 if ok and okG else 1)
" "$wallP" "$centreP" "$wallD" "$centreD" "$wallG" "$centreG" || fail "the wall column with densityFromPressure or ghostNodeDBC"
echo "wallColumn3D: OK"
