#!/bin/bash
# The paddle's active absorption on and off (issue 6's contrast) where it matters: the
# regularWaves2D flume cut to 6 m and ended by the tank's vertical wall (no sponge), dx 0.02,
# 30 s; the reflection function object at x = 3-3.6 m over 20-30 s, after the wave reflected by
# the wall has come back to the paddle. With absorption the paddle should take the returning
# wave out: the incident height there stays near H. Both runs at once, one thread each.
#   tests/validation/absorptionContrast.sh [DIR]     (default validation/absorptionContrast)
set -u
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-$root/validation/absorptionContrast}
. "$root/etc/bashrc"
PY=${PY:-python3}
one() {
  local dir=$out/$1
  rm -rf "$dir"
  mkdir -p "$out"
  cp -r "$root/tutorials/regularWaves2D" "$dir"
  cd "$dir" || exit 1
  sed -i "s|^dx .*|dx 0.02;|" system/setupDict
  sed -i "s|^endTime .*|endTime 30;|" system/controlDict
  $PY - "$2" <<'P'
import re, sys
s = open("system/setupDict").read()
s = s.replace("max     (12 0 0.8);", "max     (6 0 0.8);").replace("max     (12 0 0.5);", "max     (6 0 0.5);")
s = s.replace("max (12.1 0  1.5);", "max (6.1 0  1.5);")
open("system/setupDict", "w").write(s)
s = open("constant/waveProperties").read()
s = s[:s.index("absorbingZones")] + "absorbingZones {}\n"
open("constant/waveProperties", "w").write(s.replace("activeAbsorption yes;", "activeAbsorption %s;" % sys.argv[1]))
s = open("system/controlDict").read()
s = s.replace("gauges          ((4 0) (4.25 0) (4.6 0));", "gauges          ((3 0) (3.25 0) (3.6 0));")
s = s.replace("window          (10 20);", "window          (20 30);")
s = re.sub(r"gauges          \(\(1 0\)[^\n]*", "gauges          ((1 0) (2 0) (3 0) (4 0) (5 0));", s, count=1)
s = re.sub(r"probes\s*\{[^}]*\}", "", s, count=1)
open("system/controlDict", "w").write(s)
P
  setupCase > log.setupCase 2>&1 && OMP_NUM_THREADS=1 wcsphSolver > log.wcsphSolver 2>&1 || echo "$1: failed"
}
one absorptionOn yes &
one absorptionOff no &
wait
for c in absorptionOn absorptionOff; do
  $PY - "$c" "$out/$c/postProcessing/reflection/0/reflection.dat" <<'P'
import sys
import numpy as np
r = np.loadtxt(sys.argv[2], comments="#", ndmin=2)[-1]
print("%-14s window %.0f-%.0f s: Hi %.4f / %.4f m, Hr %.4f / %.4f m, K_R %.3f / %.3f (Goda-Suzuki / Mansard-Funke)"
      % (sys.argv[1], r[1], r[2], r[3], r[6], r[4], r[7], r[5], r[8]))
P
done
