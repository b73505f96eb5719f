#!/bin/bash
# Inertia force on a small disc, 2D, a few minutes a run (docs/validation.md, session 17): a
# channel periodic in x (2 m), 2 m deep, a fixed disc of radius a = 0.1 m at its centre, the
# tank swaying x = 0.01 sin(2 pi t) m (KC 0.31), solved in the tank's frame. Potential flow:
# Fx = rho Ca pi a^2 (0.01 (2 pi)^2) sin(2 pi t), Ca = 1 (bed, surface and periodic images
# change it by about 1-2 %). Fits Fx = c1 sin + c2 cos + c3 over 2-5 s and prints c1 / F0 (Ca)
# and c2 / F0 (a force in phase with the relative velocity, 0 in potential flow). The models
# are the cylinder tutorial's (laminar, Fourtakas 0.1, the modified DBC, beta 0.7, CFL 0.2).
#   tests/validation/addedMassDisc2D.sh DIR A_OVER_DX [paper|dfp]
# Measured in session 17 (a/dx 4.6 as case A; 1 thread, about 4 min): the paper's walls
# Ca 1.35, velocity part -1.44; dfp Ca 0.63, -1.02; before the tank-frame fix of Eq. 13,
# a/dx 4.6: 1.28, -1.36, a/dx 6.6 (16 min): 1.24, -1.32; rampTime 3 s fitted over 4-7 s:
# 1.11, -1.43. Not a check yet: the velocity part is not understood, Ca moves with the window.
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
dir=$1 aOverDx=$2 walls=${3:-paper}
. "$root/etc/bashrc"
PY=${PY:-/usr/bin/python3}
rm -rf "$dir"
cp -r "$root/tutorials/standingWave2D" "$dir"
cd "$dir"
rm -f Allrun Allclean
dx=$($PY -c "print(0.1 / $aOverDx)")
cat > system/setupDict <<D
FoamFile { version 2.0; format ascii; class dictionary; location "system"; object setupDict; }
dimension   2;
dx          $dx;
domain      { min (0 0 -0.2); max (2 0 2.6); }
geometry
{
    bed   { type box; role wall; min (0 0 0); max (2 0 2.4); open (xMin xMax zMax); }
    water { type box; role fluid; min (0 0 0); max (2 0 2); }
    disc  { type sphere; role structure; centre (1 0 1); radius 0.1; }
}
D
cat > constant/motionProperties <<D
FoamFile { version 2.0; format ascii; class dictionary; location "constant"; object motionProperties; }
tankMotion { type oscillatingLinear; amplitude (0.01 0 0); omega 6.283185307; rampTime 1; }
D
$PY - "$walls" <<'P'
import re, sys
s = open("constant/sphProperties").read()
s = re.sub(r"viscosity\s*\{.*?\}", "viscosity\n{\n    type        laminar;\n}", s, flags=re.S)
s = re.sub(r"densityDiffusion\s*\{.*?\}", "densityDiffusion\n{\n    type        Fourtakas;\n    delta       0.1;\n}", s, flags=re.S)
if sys.argv[1] == "dfp":
    s = s.replace("    beta        0.7;", "    beta        0.7;\n    densityFromPressure yes;")
open("constant/sphProperties", "w").write(s)
c = open("system/controlDict").read()
c = re.sub(r"endTime\s+[0-9.]+;", "endTime         5;", c)
c = re.sub(r"writeInterval\s+0\.4;", "writeInterval   1;", c)
c = c[: c.index("functions")] + """functions
{
    disc
    {
        type            forces;
        patches         (disc);
        CofR            (1 0 1);
        writeInterval   0.01;
    }
}
"""
open("system/controlDict", "w").write(c)
P
setupCase > log.setupCase 2>&1
wcsphSolver > log.wcsphSolver 2>&1
$PY - <<'P'
import numpy as np
f = np.loadtxt("postProcessing/disc/0/force.dat", comments="#")
m = (f[:, 0] >= 2) & (f[:, 0] <= 5)
t, fx = f[m, 0], f[m, 1]
w, a = 2 * np.pi, 0.1
F0 = 1000 * np.pi * a * a * 0.01 * w * w
M = np.stack([np.sin(w * t), np.cos(w * t), np.ones_like(t)], 1)
c = np.linalg.lstsq(M, fx, rcond=None)[0]
print(f"addedMassDisc2D: Ca {c[0] / F0:.3f} (potential flow 1), velocity part {c[1] / F0:+.3f} F0, "
      f"mean {c[2]:.2f} N/m, F0 {F0:.2f} N/m")
P
