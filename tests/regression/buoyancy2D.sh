#!/bin/bash
# Issue 5's criterion for the forces function object: a box held fully submerged in still
# water takes a vertical force equal to its buoyancy rho0 g V within 2 % (2D: per metre).
# hydrostaticTank2D with a structure block 0.2 m x 0.2 m, its top 0.1 m below the surface.
. "$(dirname "$0")/common.sh.inc"
freshCase buoyancy2D hydrostaticTank2D
setKey system/controlDict endTime 2
setKey system/controlDict writeInterval 1
sed -i 's|^geometry|geometry|' system/setupDict
$PY - <<'P'
p = "system/setupDict"
s = open(p).read()
s = s.replace("""    water
    {""", """    block
    {
        type    box;
        role    structure;
        min     (0.4 0 0.1);
        max     (0.6 0 0.3);
    }
    water
    {""")
# the block after the water, so that it removes the fluid inside it
i, j = s.index("    block\n"), s.index("    water\n")
block = s[i:j]
s = s[:i] + s[j:]
k = s.rindex("}\n\n//") if "}\n\n//" in s else s.rindex("}")
s = s[:k] + block + s[k:]
open(p, "w").write(s)
c = "system/controlDict"
t = open(c).read().replace("""    rightWall
    {""", """    block
    {
        type            forces;
        patches         (block);
        CofR            (0.5 0 0.2);
        writeInterval   0.1;
    }
    rightWall
    {""")
open(c, "w").write(t)
P
setupCase > log.setupCase || fail "setupCase: $(tail -3 log.setupCase)"
grep -q "block" log.setupCase || fail "no block group: $(cat log.setupCase)"
wcsphSolver > log.wcsphSolver 2>&1 || fail "solver: $(tail -3 log.wcsphSolver)"
$PY - <<'P'
import sys
import numpy as np
f = np.loadtxt("postProcessing/block/0/force.dat", comments="#")
B = 1000 * 9.81 * 0.2 * 0.2
last = f[f[:, 0] >= 1.0]
fz = last[:, 3].mean()
print(f"block: mean Fz over t = 1-2 s = {fz:.2f} N/m, buoyancy {B:.2f} N/m ({100 * (fz / B - 1):+.2f} %);"
      f" Fx {last[:, 1].mean():.3f} N/m")
sys.exit(0 if abs(fz / B - 1) <= 0.02 else 1)
P
echo "buoyancy2D: OK"
