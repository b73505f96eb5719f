#!/bin/bash
# Fluid leaving the domain box is removed, counted and logged (here a block of water in a
# tank without walls falls out of the domain).
. "$(dirname "$0")/common.sh.inc"
freshCase solverEscape damBreak2D
setKey system/setupDict dx 0.05
setKey system/controlDict endTime 1
cat > system/setupDict <<'D'
FoamFile { version 2.0; format ascii; class dictionary; object setupDict; }
dimension 2;
dx 0.05;
domain { min (-1 0 -1); max (2 0 2); }
geometry
{
    floor { type box; role wall; min (0 0 0); max (1 0 1); open (zMax); }
    blob  { type box; role fluid; min (1.5 0 1); max (1.8 0 1.3); }
}
D
setupCase > log.setupCase
wcsphSolver > log.wcsphSolver 2>&1 || fail "solver failed: $(tail -5 log.wcsphSolver)"
grep -q "Removed [0-9]* fluid particles outside the domain" log.wcsphSolver || fail "no removal logged"
grep -q "36 fluid particles removed outside the domain" log.wcsphSolver || fail "not all 36 counted: $(grep -i removed log.wcsphSolver | tail -2)"
echo "solverEscape: OK"
