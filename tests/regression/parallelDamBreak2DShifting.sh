#!/bin/bash
# Particle shifting under MPI (docs/models.md): damBreak2D at dx = 0.02 with Fickian shifting,
# Fourtakas diffusion and double precision, decomposed into 2 and 3 slabs, matches the serial run
# particle by particle after 200+ steps (tolerance 1e-6 relative, as parallelDamBreak2D): each
# owner shifts its particles from the mid-step positions of its neighbours, ghosts included.
# The serial run also differs from the same run without shifting by more than the tolerance, so
# the comparison sees the shift.
. "$(dirname "$0")/common.sh.inc"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
freshCase parallelDamBreak2DShifting damBreak2D
setKey system/setupDict dx 0.02
setKey system/controlDict endTime 0.04
setKey system/controlDict writeInterval 0.02
printf 'precision double;\ndensityDiffusion { type Fourtakas; delta 0.1; }\n' >> constant/sphProperties
setupCase > log.setupCase
base=$PWD
rm -rf ../noShift
cp -r "$base" ../noShift
printf 'shifting fickian;\n' >> constant/sphProperties
for n in 2 3; do rm -rf ../p$n; cp -r "$base" ../p$n; done
wcsphSolver > log.wcsphSolver 2>&1 || fail "serial run failed: $(tail -3 log.wcsphSolver)"
grep -q "fickian shifting" log.wcsphSolver || fail "the log does not name the shifting"
steps=$(grep -o "End of run: [0-9]* steps" log.wcsphSolver | grep -o "[0-9]*")
[ "$steps" -ge 200 ] || fail "only $steps steps: the comparison needs 200"
(cd ../noShift && wcsphSolver > log.wcsphSolver 2>&1) || fail "run without shifting failed"
if $PY "$checks/compareParticles.py" --tol 1e-6 "$base/0.04/particles.h5" ../noShift/0.04/particles.h5 > /dev/null; then
  fail "shifting changed nothing the comparison can see"
fi
for n in 2 3; do
  cd ../p$n
  slabRun $n "$steps" "$base" 0.04
done
echo "parallelDamBreak2DShifting: OK"
