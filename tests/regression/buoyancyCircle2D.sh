#!/bin/bash
# The forces function object on a curved body: a circle of radius a = 0.23 m (the cylinder's)
# held 0.5 m deep in still water at dx 0.025 (a/dx 9.2) takes a vertical force equal to its
# buoyancy rho0 g pi a^2 within 4 % (2D: per metre). Measured in session 11: +2.6 % at
# dx 0.025 and +5.9 % at dx 0.05 (a/dx 4.6): the fluid keeps a gap of about a particle from
# the wall, so the body acts a little larger. The pressure integrated over the circle
# (surfacePressureForces, the hydrostatic part carried to the face) within 5 %: it reads the
# fluid's own pressure, whose vertical gradient away from the circle was +1.2 % and +4.1 % off
# rho0 g at t = 1 and 2 s (the tank's start-up oscillation); measured +3.7 % (session 21).
. "$(dirname "$0")/common.sh.inc"
freshCase buoyancyCircle2D hydrostaticTank2D
setKey system/setupDict dx 0.025
setKey system/setupDict depth 1.0
setKey system/controlDict endTime 2
setKey system/controlDict writeInterval 1
sed -i 's/max     (1 0 0.6);/max     (1.5 0 1.4);/; s/max     (1 0 \$depth);/max     (1.5 0 $depth);/' system/setupDict
$PY - <<'P'
p = "system/setupDict"
s = open(p).read()
k = s.rindex("}")  # the circle after the water, so that it removes the fluid inside it
s = s[:k] + """    circle
    {
        type    sphere;
        role    structure;
        centre  (0.75 0 0.5);
        radius  0.23;
    }
""" + s[k:]
open(p, "w").write(s)
c = "system/controlDict"
t = open(c).read()
t = t[:t.index("functions")] + """functions
{
    circle { type forces; patches (circle); CofR (0.75 0 0.5); writeInterval 0.01; }
    circleSurface
    {
        type surfacePressureForces; CofR (0.75 0 0.5); writeInterval 0.01;
        surface { type cylinder; point1 (0.75 -0.5 0.5); point2 (0.75 0.5 0.5); radius 0.23; }
    }
}
"""
open(c, "w").write(t)
P
setupCase > log.setupCase || fail "setupCase: $(tail -3 log.setupCase)"
grep -q "circle" log.setupCase || fail "no circle group: $(cat log.setupCase)"
wcsphSolver > log.wcsphSolver 2>&1 || fail "solver: $(tail -3 log.wcsphSolver)"
$PY "$checks/buoyancy.py" circle --volume "$($PY -c 'import math; print(math.pi * 0.23 ** 2)')" --tol 0.04 || fail "circle: Fz off its buoyancy"
$PY "$checks/buoyancy.py" circleSurface --volume "$($PY -c 'import math; print(math.pi * 0.23 ** 2)')" --tol 0.05 ||
  fail "circleSurface: the pressure integrated over the face off the buoyancy"
echo "buoyancyCircle2D: OK"
