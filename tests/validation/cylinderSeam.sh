#!/bin/bash
# The §6 cylinder's foot in still water, the two wall models (docs/validation.md, session 15):
# verticalCylinder3D cut to a 1.2 m x 1.2 m tank (no paddle, no waves), dx 0.05, the cylinder
# at its centre going down through the bed (as the tutorial) or standing on it, with the paper's
# walls or densityFromPressure, 4 s, the four runs at once on one thread each. Prints per run
# the fluid particles lost and the step-to-step scatter of the in-line force (its standard
# deviation about a running mean of 9 samples, 3-4 s). Measured in session 15: through the bed
# with densityFromPressure lost fluid through the seam (172 particles) and its force scattered
# by 98 N; the other three lost none and scattered by under 0.5 N. Since session 16 setupCase
# keeps the bed's particles in the cylinder's skin (docs/geometry.md) and none is lost. Since
# session 30 the runs start relaxed beside the cylinder, as the tutorial (relax=lattice: not);
# since session 34 they are at the tutorial's h = 2.5 dx with 5 wall layers.
#   [relax=lattice] tests/validation/cylinderSeam.sh [DIR]   (default validation/cylinderSeam)
set -u
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-$root/validation/cylinderSeam}
. "$root/etc/bashrc"
PY=${PY:-/usr/bin/python3}
. "$root/tests/validation/suite.sh"  # setCylinderOnBed, setWalls (functions only)
one() {  # NAME: through|onbed - paper|dfp
  local dir=$out/$1
  rm -rf "$dir"
  mkdir -p "$out"
  cp -r "$root/tutorials/verticalCylinder3D" "$dir"
  cd "$dir" || exit 1
  rm constant/waveProperties
  [ "${1%%-*}" = through ] || setCylinderOnBed
  [ "${relax:-}" != lattice ] || setCylinderRelax lattice || exit 1
  setWalls "${1#*-}" || exit 1
  $PY - <<'P' || exit 1
import re
s = open("system/setupDict").read()
s = re.sub(r"    paddle .*?\n    \}\n", "", s, flags=re.S)
for a, b in (("max (12.1 5.3 1.5);", "max (1.5 1.5 1.5);"), ("max     (12 5 0.8);", "max     (1.2 1.2 0.8);"),
             ("min     (-0.1 0 0);", "min     (0 0 0);"),
             ("max     (12 5 $depth);", "max     (1.2 1.2 $depth);"), ("min     (0.2 0 0);", "min     (0 0 0);"),
             ("point1  (6.6 2.5 ", "point1  (0.6 0.6 "), ("point2  (6.6 2.5 0.8);", "point2  (0.6 0.6 0.8);")):
    assert a in s, a
    s = s.replace(a, b)
open("system/setupDict", "w").write(s)
c = open("system/controlDict").read()
c = re.sub(r"endTime\s+[0-9.]+;", "endTime         4;", c).replace("CofR            (6.6 2.5 0);", "CofR            (0.6 0.6 0);")
c = c.replace("(6.6 2.5 0);", "(0.6 0.6 0);").replace("(6.6 2.5 0.8);", "(0.6 0.6 0.8);")  # cylinderPressure
open("system/controlDict", "w").write(re.sub(r"    surfaceElevation .*?\n    \}\n", "", c, flags=re.S))
P
  setupCase > log.setupCase 2>&1 && OMP_NUM_THREADS=1 wcsphSolver > log.wcsphSolver 2>&1 || echo "$1: failed"
}
for v in through-paper through-dfp onbed-paper onbed-dfp; do one $v & done
wait
cd "$out" || exit 1
$PY - <<'P'
import re
import numpy as np
for v in ("through-paper", "through-dfp", "onbed-paper", "onbed-dfp"):
    lost = re.findall(r"\(total (\d+)\)", open(v + "/log.wcsphSolver").read())
    f = np.loadtxt(v + "/postProcessing/cylinder/0/force.dat", comments="#")
    s = (f[:, 0] >= 3) & (f[:, 0] < 4)
    d = (f[s, 1] - np.convolve(f[s, 1], np.ones(9) / 9, "same"))[5:-5]
    print("%-14s fluid lost %6s   in-line force scatter (3-4 s) %7.2f N" % (v, lost[-1] if lost else 0, d.std()))
P
