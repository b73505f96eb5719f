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
$PY "$checks/buoyancy.py" block --volume "0.04" --tol 0.02 || fail "block: Fz off its buoyancy"
echo "buoyancy2D: OK"
