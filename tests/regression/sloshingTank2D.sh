#!/bin/bash
# A moving tank (constant/motionProperties, solved in its frame), tutorials/sloshingTank2D
# swayed gently off resonance: A = 1 cm at omega = 0.8 omega_1 (3.812 rad/s), dx 0.01, 9.5 s.
# The forced response of the water level 2 cm from each wall against linear theory
# (checks/sloshing.py: the modal sum of Faltinsen & Timokha) within 10 %, in phase; the run
# loses no particle and none crosses a wall. Then a bad motion type lists the valid ones.
. "$(dirname "$0")/common.sh.inc"
freshCase sloshingTank2D sloshingTank2D
setKey system/controlDict endTime 9.5
setKey system/controlDict writeInterval 1
sed -i 's/^    amplitude .*/    amplitude   (0.01 0 0);/; s/^    omega .*/    omega       3.812;/; s/^    rampTime .*/    rampTime    1.65;/' \
  constant/motionProperties
setupCase > log.setupCase
wcsphSolver > log.wcsphSolver 2>&1 || fail "the solver failed: $(tail -5 log.wcsphSolver)"
grep -q "Tank motion oscillatingLinear: amplitude (0.01 0 0) m, omega 3.812" log.wcsphSolver || fail "no tank motion"
$PY "$checks/sloshing.py" . --A 0.01 --omega 3.812 --window 2.5 9.5 --tol 0.1 || fail "the swayed tank is off linear theory"
$PY "$checks/runSummary.py" . > summary.txt
grep -Eq "^removed +0$" summary.txt && grep -Eq "^wallCrossings +0$" summary.txt || fail "$(cat summary.txt)"
sed -i 's/oscillatingLinear/oscillatingRoll/' constant/motionProperties
if wcsphSolver > log.bad 2>&1; then fail "an unknown tank motion was accepted"; fi
grep -q "motionProperties:[0-9]*: key 'type'" log.bad && grep -q "valid: oscillatingLinear" log.bad || fail "unclear error: $(cat log.bad)"
echo "sloshingTank2D: OK"
