#!/bin/bash
# The walls in front of a paddle (docs/boundaries.md, "Walls a body moves past"): the cylinder
# tutorial's paddle, wave (case A: H 6 cm, T 1.2 s, d 0.5 m) and scheme in a flume 3 m x 0.5 m
# with side walls and no cylinder, dx 0.05, 3 s (two and a half strokes). A wall particle's
# continuity counts its fluid neighbours only, so the bed and side walls in front of the paddle
# read the water it pushes away as expansion (held at rho0) and its return as compression; before
# they took their density from their pressure they rose 35 kg/m^3 in three strokes (this case
# with the reset taken out: 35.25; with it: 1.66, at h = 1.5 dx, the tutorial's until session 33;
# 0.66 at its 2.5 dx now).
# Checks, over the walls within 0.1-0.35 m of x = 0 and below z = 0.4 m, the largest rise of a
# particle's density over its start: within 5 kg/m^3 (its Tait pressure, c0^2 drho = 2 450 Pa, in
# the (1 - beta) share of Eq. 13 is then at most 15 % of the bed's hydrostatic 4 900 Pa); and no
# fluid behind the paddle's face, none past a wall's first layer.
. "$(dirname "$0")/common.sh.inc"
freshCase paddleFlume3D verticalCylinder3D
f=system/setupDict
$PY - "$f" <<'P'
import sys
f = sys.argv[1]
s = open(f).read()
a, b = s.index("    cylinder  "), s.index("    water")
s = s[:a] + s[b:]  # no cylinder
for old, new in [("(12.1 5.3 1.5)", "(3.1 0.8 1.5)"), ("(12 5 0.8)", "(3 0.5 0.8)"), ("(0.2 5 0.8)", "(0.2 0.5 0.8)"),
                 ("(12 5 $depth)", "(3 0.5 $depth)")]:
    assert s.count(old) == 1, old
    s = s.replace(old, new)
open(f, "w").write(s)
P
sed 's|//.*||' $f | grep -q cylinder && fail "the cylinder entry is still in $f"
sed -i 's/x0              9;/x0              2;/; s/length          3;/length          1;/' constant/waveProperties
grep -q "x0              2;" constant/waveProperties || fail "the sponge's edits did not apply"
$PY - system/controlDict <<'P'
import re, sys
f = sys.argv[1]
c = open(f).read()
c = re.sub(r"functions\s*\{.*\}\s*\n\s*// \*", "functions\n{\n}\n\n// *", c, flags=re.S)
open(f, "w").write(c)
P
setKey system/controlDict endTime 3
setKey system/controlDict writeInterval 0.1
setupCase > log.setupCase || fail "setupCase: $(tail -3 log.setupCase)"
wcsphSolver > log.wcsphSolver 2>&1 || fail "solver: $(tail -3 log.wcsphSolver)"
grep "End of run" log.wcsphSolver
export checks
$PY - . <<'P' || fail "the walls in front of the paddle"
import os, sys
import numpy as np
sys.path.insert(0, os.environ["checks"])
import particles
case = sys.argv[1]
dx, W = 0.05, 0.5
ts = particles.times(case)
d0 = particles.read(case, ts[0])
start = dict(zip(d0["id"], d0["density"]))
rise, behind, through = 0.0, 0, 0
for t in ts:
    d = particles.read(case, t)
    p, ty = d["position"], d["type"]
    pad = ty == 2
    face = p[pad, 0].max() + dx / 2
    near = (ty == 1) & (p[:, 0] > 0.1) & (p[:, 0] < 0.35) & (p[:, 2] < 0.4)
    rise = max(rise, max(d["density"][i] - start[d["id"][i]] for i in np.where(near)[0]))
    q = p[ty == 0]
    behind = max(behind, int((q[:, 0] < face - dx / 4).sum()))
    through = max(through, int(((q[:, 1] < -dx / 2) | (q[:, 1] > W + dx / 2) | (q[:, 2] < -dx / 2)).sum()))
print("  walls in front of the paddle: largest density rise %.2f kg/m^3 (bound 5); fluid behind the paddle %d, "
      "past a wall's first layer %d" % (rise, behind, through))
sys.exit(0 if rise <= 5 and behind == 0 and through == 0 else 1)
P
echo "paddleFlume3D: OK"
