#!/bin/bash
# Inertia force on a small disc, 2D, a few minutes a run (docs/validation.md, sessions 17-18): a
# channel periodic in x (2 m), 2 m deep, a fixed disc of radius a = 0.1 m at its centre, the
# tank swaying x = 0.01 sin(2 pi t) m (KC 0.31), solved in the tank's frame. Potential flow:
# Fx = rho Ca pi a^2 (0.01 (2 pi)^2) sin(2 pi t), Ca = 1 (bed, surface and periodic images
# change it by about 1-2 %). Fits Fx = c1 sin + c2 cos + c3 over 2-5 s and prints c1 / F0 (Ca)
# and c2 / F0 (a force in phase with the relative velocity, 0 in potential flow); the same fit
# to the horizontal velocity at six probes (far field, above, below, beside and before/behind the
# disc, in units of the far field's x0 omega; potential flow: -1 cos, with 1 + a^2/r^2 above and
# below and 1 - a^2/r^2 before and behind); and to the force of the pressure on a ring of 36
# probes at r = 0.17 m (equal to the disc's in linear potential flow: the annulus between holds
# no net momentum change). The models are the cylinder tutorial's (laminar, Fourtakas 0.1, the
# modified DBC, beta 0.7, CFL 0.2).
#   tests/validation/addedMassDisc2D.sh DIR A_OVER_DX [paper|dfp|beta1dfp|dbc|ghost] [DENSITY_DIFFUSION]
# (beta1dfp: beta 1 with densityFromPressure; dbc: the plain dynamic boundary; the fourth argument
# replaces Fourtakas, e.g. MolteniColagrossi.) Measured (session 18, 1 thread, 90 s at a/dx 4.6):
# paper Ca 1.25, velocity part -1.61, the ring 1.84 / -0.60; beta1dfp 0.63 / -0.95, the ring
# 1.15 / -0.45; dbc 1.68 / -1.63. The disc's force scatters by about 0.8 F0 (rms), so one
# period's fit moves by about 0.15 F0. Not a check: the velocity part is not understood.
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
dir=$1 aOverDx=$2 walls=${3:-paper} diffusion=${4:-Fourtakas}
. "$root/etc/bashrc"
PY=${PY:-/usr/bin/python3}
rm -rf "$dir"
mkdir -p "$(dirname "$dir")"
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
$PY - "$walls" "$diffusion" <<'P'
import math, re, sys
s = open("constant/sphProperties").read()
s = re.sub(r"viscosity\s*\{.*?\}", "viscosity\n{\n    type        laminar;\n}", s, flags=re.S)
s = re.sub(r"densityDiffusion\s*\{.*?\}", "densityDiffusion\n{\n    type        " + sys.argv[2] + ";\n    delta       0.1;\n}", s, flags=re.S)
walls = {"paper": "    beta        0.7;", "dfp": "    beta        0.7;\n    densityFromPressure yes;",
         "beta1dfp": "    beta        1;\n    densityFromPressure yes;"}
if sys.argv[1] in ("dbc", "ghost"):
    t = {"dbc": "DBC", "ghost": "ghostNodeDBC"}[sys.argv[1]]
    s = re.sub(r"boundary\s*\{.*?\}", "boundary\n{\n    type        " + t + ";\n}", s, flags=re.S)
elif sys.argv[1] in walls:
    s = s.replace("    beta        0.7;", walls[sys.argv[1]])
else:
    sys.exit("addedMassDisc2D.sh: walls '%s': expected one of paper, dfp, beta1dfp, dbc, ghost" % sys.argv[1])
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
    ring
    {
        type            probes;
        fields          (p);
        probeLocations  (%s);
        writeInterval   0.01;
    }
    flow
    {
        type            probes;
        fields          (U);
        probeLocations  ((0.3 0 1) (1 0 1.5) (1 0 0.5) (1 0 0.85) (0.85 0 1) (1.15 0 1));
        writeInterval   0.01;
    }
}
"""
open("system/controlDict", "w").write(c % " ".join(
    "(%.5f 0 %.5f)" % (1 + 0.17 * math.cos(math.pi * k / 18), 1 + 0.17 * math.sin(math.pi * k / 18)) for k in range(36)))
P
setupCase > log.setupCase 2>&1
wcsphSolver > log.wcsphSolver 2>&1
$PY - <<'P'
import numpy as np
w, a = 2 * np.pi, 0.1
F0 = 1000 * np.pi * a * a * 0.01 * w * w


def fit(rows, v):
    """v ~ c0 sin(w t) + c1 cos(w t) + c2 over 2-5 s (rows[:, 0] the time)."""
    m = (rows[:, 0] >= 2) & (rows[:, 0] <= 5)
    t = rows[m, 0]
    return np.linalg.lstsq(np.stack([np.sin(w * t), np.cos(w * t), np.ones_like(t)], 1), v[m], rcond=None)[0]


f = np.loadtxt("postProcessing/disc/0/force.dat", comments="#")
c = fit(f, f[:, 1])
u = np.array([[float(v) for v in l.replace("(", " ").replace(")", " ").split()]
              for l in open("postProcessing/flow/0/U.dat") if not l.startswith("#")])
for i, where in enumerate(("far field (0.3, 1)", "above, r 0.5", "below, r 0.5", "below, r 0.15",
                           "before, r 0.15", "behind, r 0.15")):
    cu = fit(u, u[:, 1 + 3 * i]) / (0.01 * w)
    print(f"  u_x {where:20s} sin {cu[0]:+.3f} cos {cu[1]:+.3f} mean {cu[2]:+.3f} (x0 omega)")
r = np.loadtxt("postProcessing/ring/0/p.dat", comments="#")
th = 2 * np.pi * np.arange(36) / 36
cr = fit(r, -(r[:, 1:] * np.cos(th)).sum(1) * (2 * np.pi / 36) * 0.17) / F0  # -(ring integral of p n_x)
print(f"  pressure on the ring r 0.17 m: sin {cr[0]:+.3f} cos {cr[1]:+.3f} F0")
print(f"addedMassDisc2D: Ca {c[0] / F0:.3f} (potential flow 1), velocity part {c[1] / F0:+.3f} F0, "
      f"mean {c[2]:.2f} N/m, F0 {F0:.2f} N/m")
P
