#!/bin/bash
# Runs the damBreak2D tutorial's Allrun on a copy at a coarse spacing, and checks that each
# step wrote what it should (time folder, XDMF side-cars, VTK series).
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
ls VTK/*.vtp > /dev/null || fail "no .vtp files"
grep -q "total" log.setupCase || fail "setupCase log has no summary"
# 20 x 40 fluid particles at dx = 0.05 in the 1 m x 2 m column.
grep -Eq "column +fluid +800 particles" log.setupCase || fail "column should have 800 particles: $(grep column log.setupCase)"
echo "tutorialPipeline: OK"
