#!/bin/bash
# Runs the damBreak2D tutorial's Allrun on a copy at a coarse spacing, and checks that each
# step wrote what it should: time folder, decomposition into 2 processors, parallel run,
# reconstruction, function objects (during the run and by postProcess), XDMF, VTK series.
set -euo pipefail
: "${SPH_BIN:?}" "${SPH_SOURCE_DIR:?}" "${SPH_WORK:?}"
export PATH="$SPH_BIN:$SPH_SOURCE_DIR/bin:$PATH"
export SPH_RUN_FUNCTIONS="$SPH_SOURCE_DIR/bin/RunFunctions"
work="$SPH_WORK/tutorialPipeline"
rm -rf "$work"; mkdir -p "$work"
cp -r "$SPH_SOURCE_DIR/tutorials/damBreak2D" "$work/"
cd "$work/damBreak2D"
sed -i 's/^dx .*/dx          0.05;/' system/setupDict
sed -i 's/^endTime .*/endTime         0.02;/; s/^writeInterval .*/writeInterval   0.01;/' system/controlDict
./Allrun
fail() { echo "FAIL: $*"; exit 1; }
[ -f 0/particles.h5 ] || fail "no 0/particles.h5"
[ -f 0/particles.xmf ] || fail "no 0/particles.xmf"
[ -f particles.xmf ] || fail "no temporal particles.xmf"
[ -f VTK/damBreak2D.pvd ] || fail "no VTK/damBreak2D.pvd"
for p in processor0 processor1; do
  [ -f $p/0.02/particles.h5 ] || fail "no $p/0.02/particles.h5 (parallel run)"
  [ -f $p/0.02/uniform/decomposition ] || fail "no $p/0.02/uniform/decomposition"
done
grep -q "2 MPI processes" log.wcsphSolver || fail "the solver did not run on 2 processes: $(head -20 log.wcsphSolver)"
[ -f 0.02/particles.h5 ] || fail "reconstructCase wrote no 0.02/particles.h5"
[ -f postProcessing/waterLevels/0/surfaceElevation.dat ] || fail "no waterLevels output from the parallel run"
[ -f postProcessing/wallPressure/0/p.dat ] || fail "postProcess -func wallPressure wrote nothing"
ls VTK/*.vtp > /dev/null || fail "no .vtp files"
grep -q "total" log.setupCase || fail "setupCase log has no summary"
# 20 x 40 fluid particles at dx = 0.05 in the 1 m x 2 m column.
grep -Eq "column +fluid +800 particles" log.setupCase || fail "column should have 800 particles: $(grep column log.setupCase)"
echo "tutorialPipeline: OK"
