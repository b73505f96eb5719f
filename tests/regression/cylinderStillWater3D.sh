#!/bin/bash
# Still water round verticalCylinder3D's pile at h = 2.5 dx (a/h = 1.84): the tutorial's scheme and
# cylinder (through the bed, 5 layers as the support needs) in a 1.2 m x 1.2 m tank with no paddle,
# dx 0.05, 1 s. With fluid laid down to 0.75 dx from the cylinder's particles (the default before
# session 29) still water entered the cylinder within 1 s in a 2 m tank (1 to 11 particles inside
# r < a, docs/validation.md); setupCase's default minWallDistance is now h/2 up to 0.95 dx. The
# check: no fluid particle inside the cylinder's surface in any time folder, and none lost.
# `minWall=0.75` runs it with the old distance. The speeds are printed, not bounded: the lattice
# cut by the curved face drives a flow up along it (about 0.1 m/s, session 29, docs/validation.md).
. "$(dirname "$0")/common.sh.inc"
freshCase cylinderStillWater3D verticalCylinder3D
rm constant/waveProperties
sed -i 's/^hCoef .*/hCoef           2.5;/; s/^\(    cflNumber  *\)[0-9.]*;/\10.4;/' constant/sphProperties
cat > system/setupDict <<EOF
FoamFile { version 2.0; format ascii; class dictionary; location "system"; object setupDict; }
dimension   3;
dx          0.05;
depth       0.5;
wallLayout { layers 5; }
${minWall:+minWallDistance $minWall;}
domain { min (5.7 1.6 -0.3); max (7.5 3.4 1.2); }
geometry
{
    tank     { type box; role wall; min (6.0 1.9 0); max (7.2 3.1 0.8); open (zMax); }
    cylinder { type cylinder; role structure; point1 (6.6 2.5 -0.3); point2 (6.6 2.5 0.8); radius 0.23; }
    water    { type box; role fluid; min (6.0 1.9 0); max (7.2 3.1 \$depth); }
}
EOF
cat > system/controlDict <<EOF
FoamFile { version 2.0; format ascii; class dictionary; location "system"; object controlDict; }
application wcsphSolver;
startFrom latestTime; startTime 0; stopAt endTime; endTime 1;
deltaT 1e-4; maxDeltaT 1e-3;
writeControl adjustableRunTime; writeInterval 0.25;
EOF
setupCase > log.setupCase || fail "setupCase: $(tail -3 log.setupCase)"
grep -q "h = 0.125 m" log.setupCase || fail "the case is not at h = 2.5 dx: $(head -1 log.setupCase)"
wcsphSolver > log.wcsphSolver 2>&1 || fail "solver: $(tail -3 log.wcsphSolver)"
$PY - . <<'P' || fail "fluid inside the cylinder, or lost"
import os, sys
import numpy as np
sys.path.insert(0, os.environ["SPH_SOURCE_DIR"] + "/tests/regression/checks")
import particles
a = 0.23
n0, ok = None, True
for t in particles.times(sys.argv[1]):
    d = particles.read(sys.argv[1], t)
    fl = d["type"] == 0
    p = d["position"][fl]
    r = np.hypot(p[:, 0] - 6.6, p[:, 1] - 2.5)
    inside, speed = int((r < a).sum()), float(np.linalg.norm(d["velocity"][fl], axis=1).max())
    n0 = fl.sum() if n0 is None else n0
    print("  t = %-5s fluid %d, inside r < a: %d (nearest to the axis %.3f m), max speed %.4f m/s"
          % (t, fl.sum(), inside, r.min(), speed))
    ok &= inside == 0 and fl.sum() == n0
print("cylinderStillWater3D: bound 0 inside r < a, no fluid lost")
sys.exit(0 if ok else 1)
P
echo "cylinderStillWater3D: OK"
