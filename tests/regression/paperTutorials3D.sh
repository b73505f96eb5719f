#!/bin/bash
# The paper's 3D tutorials (issue 8) set up and start: verticalCylinder3D (§6) and
# verticalBreakwater3D (§5, with and without the breakwater). setupCase makes the plates, the
# structure and the water; a coarse run of each (dx 0.1 / 0.04, 0.1 s) writes the forces on the
# structure and the gauges. Their validation runs are bin/validate --standard / --full.
. "$(dirname "$0")/common.sh.inc"
freshCase verticalCylinder3D verticalCylinder3D
setupCase -dry-run > log.dry
# 1 438 at dx 0.05, through the bed's 5 layers
grep -Eq "cylinder +structure +14[0-9]{2} particles" log.dry || fail "no cylinder through the bed: $(cat log.dry)"
grep -q "paddle_19 " log.dry || fail "not 20 plates across the 5 m basin"
setKey system/setupDict dx 0.1
setKey system/controlDict endTime 0.1
setupCase > log.setupCase
OMP_NUM_THREADS=2 wcsphSolver > log.wcsphSolver 2>&1 || fail "cylinder run: $(tail -5 log.wcsphSolver)"
[ "$(grep -vc '^#' postProcessing/cylinder/0/force.dat)" -ge 9 ] || fail "no force on the cylinder"
[ "$(grep -vc '^#' postProcessing/cylinderPressure/0/force.dat)" -ge 9 ] || fail "no pressure integral over the cylinder"
[ -s postProcessing/surfaceElevation/0/surfaceElevation.dat ] || fail "no gauges"
for variant in with without; do
  freshCase "verticalBreakwater3D-$variant" verticalBreakwater3D
  if [ $variant = without ]; then
    sed -i '/^    breakwater /,/^    }/d' system/setupDict
    sed -i '/^    breakwater$/,/^    }/d' system/controlDict
  fi
  setKey system/setupDict dx 0.04
  setKey system/controlDict endTime 0.1
  setupCase > log.setupCase
  if [ $variant = with ]; then
    grep -Eq "breakwater +structure" log.setupCase || fail "no breakwater"
  elif grep -q "breakwater" log.setupCase; then
    fail "the breakwater is still there"
  fi
  OMP_NUM_THREADS=2 wcsphSolver > log.wcsphSolver 2>&1 || fail "breakwater run ($variant): $(tail -5 log.wcsphSolver)"
  [ "$(grep -c '^# Gauge' postProcessing/surfaceElevation/0/surfaceElevation.dat)" = 10 ] || fail "not ten gauges"
done
[ -s ../../verticalBreakwater3D-with/case/postProcessing/breakwater/0/force.dat ] || fail "no force on the breakwater"
echo "paperTutorials3D: OK"
