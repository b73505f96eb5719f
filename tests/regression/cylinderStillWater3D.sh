#!/bin/bash
# Still water round verticalCylinder3D's pile (the tutorial's scheme and cylinder, through the
# bed) in a 1.2 m x 1.2 m tank with no paddle, dx 0.05, 1 s. Three runs (docs/validation.md, session 29):
# - h = 2.5 dx (a/h = 1.84, 5 layers as the support needs): with fluid laid down to 0.75 dx from
#   the cylinder's particles (the default before session 29) still water entered the cylinder
#   (1 to 5 particles inside r < a by 1 s); setupCase's default minWallDistance is now h/2 up to
#   0.95 dx. Check: no fluid inside r < a in any time folder, none lost. (`minWall=0.75`: the old
#   distance.)
# - h = 1.5 dx (the tutorial's until session 33) with `fluidLayers 3;` on the cylinder: the lattice cut by the
#   curved face drives the water beside it up the face (mean vertical speed within 0.07 m of it
#   0.10-0.13 m/s in a 2 m tank, 1-2 s); rings of fluid about it do not (-0.02 ... 0.00 m/s).
#   Check: that mean below 0.03 m/s in magnitude at 0.5 and 1 s, no fluid inside r < a.
#   (`layers=0`: the lattice, which fails it.)
# - h = 2.5 dx (the tutorial's) with `relaxFluid { band 0.3; }` on the cylinder (session 30): the
#   fluid within 0.3 m of the face relaxed before the run (FluidRelaxation.hpp). Check: as the
#   rings, |mean v_z| <= 0.03 m/s (measured +0.003 / +0.006 at 0.5 / 1 s with the tutorial's delta
#   0.02; +0.001 ... +0.004 with delta 0.1, +0.016 ... +0.024 with the top 2h held before session
#   31, +0.106 from the lattice). (`relax=`: the lattice, which fails it; `only=1`: this run
#   alone; `relaxHCoef=1.5`: it at h = 1.5 dx, +0.005 / +0.008 measured, +0.11 ... +0.12 from the
#   lattice.)
. "$(dirname "$0")/common.sh.inc"
run() {  # NAME HCOEF WALLLAYERS FLUIDLAYERS [RELAXFLUID]
  freshCase "cylinderStillWater3D/$1" verticalCylinder3D
  local relax=""
  [ -z "${5:-}" ] || relax="relaxFluid { $5 }"
  rm constant/waveProperties
  sed -i "s/^hCoef .*/hCoef           $2;/; s/^\(    cflNumber  *\)[0-9.]*;/\10.4;/" constant/sphProperties
  cat > system/setupDict <<EOF
FoamFile { version 2.0; format ascii; class dictionary; location "system"; object setupDict; }
dimension   3;
dx          0.05;
depth       0.5;
wallLayout { layers $3; }
${minWall:+minWallDistance $minWall;}
domain { min (5.7 1.6 -0.3); max (7.5 3.4 1.2); }
geometry
{
    tank     { type box; role wall; min (6.0 1.9 0); max (7.2 3.1 0.8); open (zMax); }
    cylinder { type cylinder; role structure; point1 (6.6 2.5 -0.3); point2 (6.6 2.5 0.8); radius 0.23;
               fluidLayers $4; $relax }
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
  setupCase > log.setupCase || fail "$1: setupCase: $(tail -3 log.setupCase)"
  grep -q "h = $(awk -v c="$2" 'BEGIN { print c * 0.05 }') m" log.setupCase ||
    fail "$1: the case is not at h = $2 dx: $(head -1 log.setupCase)"
  wcsphSolver > log.wcsphSolver 2>&1 || fail "$1: solver: $(tail -3 log.wcsphSolver)"
}
check() {  # NAME FACEBOUND (m/s; empty: not bounded)
  $PY - . "$2" <<'P' || fail "$1: fluid inside the cylinder, lost, or flowing up its face"
import os, sys
import numpy as np
sys.path.insert(0, os.environ["SPH_SOURCE_DIR"] + "/tests/regression/checks")
import particles
a, bound = 0.23, (float(sys.argv[2]) if sys.argv[2] else None)
n0, ok = None, True
for t in particles.times(sys.argv[1]):
    d = particles.read(sys.argv[1], t)
    fl = d["type"] == 0
    p, v = d["position"][fl], d["velocity"][fl]
    r = np.hypot(p[:, 0] - 6.6, p[:, 1] - 2.5)
    face = r < a + 0.07
    inside, up = int((r < a).sum()), float(v[face, 2].mean())
    n0 = fl.sum() if n0 is None else n0
    print("  t = %-5s fluid %d, inside r < a: %d (nearest to the axis %.3f m), within 0.07 m of the face:"
          " mean v_z %+.4f m/s, max speed %.4f m/s" % (t, fl.sum(), inside, r.min(), up,
                                                      float(np.linalg.norm(v[face], axis=1).max())))
    ok &= inside == 0 and fl.sum() == n0
    if bound is not None and float(t) in (0.5, 1.0):
        ok &= abs(up) <= bound
print("  bound: 0 inside r < a, no fluid lost%s" % ("" if bound is None else ", |mean v_z| at the face <= %g m/s" % bound))
sys.exit(0 if ok else 1)
P
}
[ -n "${only:-}" ] || { run h2.5 2.5 5 0; check h2.5 ""; }
[ -n "${only:-}" ] || { run h1.5-fluidLayers 1.5 3 "${layers:-3}"; check h1.5-fluidLayers 0.03; }
rh=${relaxHCoef:-2.5}  # relaxHCoef=1.5: that run at h = 1.5 dx (walls as thick as the support 2h)
[[ "$rh" =~ ^[0-9]*\.?[0-9]+$ ]] || fail "relaxHCoef: a number, not '$rh'"
run "h$rh-relaxed" "$rh" "$(awk -v c="$rh" 'BEGIN { n = int(2 * c); print (n < 2 * c ? n + 1 : n) }')" 0 "${relax-band 0.3; iterations 300;}"
check "h$rh-relaxed" 0.03
echo "cylinderStillWater3D: OK"
