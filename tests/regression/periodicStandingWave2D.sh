#!/bin/bash
# Periodic boundaries (issue 6) and periodic boundaries across processes (issue 7):
# tutorials/standingWave2D, one wavelength in a channel periodic in x.
#  1. Physics: the gauges at x = 0 (on the periodic face) and x = L/2 oscillate with the
#     linear-theory period within 3 % and keep >= 70 % of the amplitude over two periods;
#     the node at L/4 stays below 30 % of it (checks/standingWave.py).
#  2. MPI: 1-4 processes (slabs along x, so the first and last subdomains are neighbours
#     through the periodic face) match the serial run particle by particle (1e-6, double
#     precision) after 200+ steps, and write the same gauge series.
. "$(dirname "$0")/common.sh.inc"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
freshCase periodicStandingWave2D standingWave2D
./Allrun > /dev/null || fail "Allrun failed: $(tail -5 log.wcsphSolver)"
grep -q "particles dropped: on another across a periodic face" log.setupCase ||
  fail "setupCase did not drop the duplicate column of the staggered layer"
grep -q "^  periodic in x: period " log.wcsphSolver || fail "the solver's log does not say the case is periodic in x"
$PY "$checks/standingWave.py" . || fail "the standing wave is off theory"

freshCase periodicStandingWave2D-mpi standingWave2D
setKey system/controlDict endTime 0.06
setKey system/controlDict writeInterval 0.03
echo "precision double;" >> constant/sphProperties
printf 'FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\nnumberOfSubdomains 2;\nmethod slab;\n' > system/decomposeParDict
setupCase > log.setupCase
base=$PWD
for n in 1 2 3 4; do rm -rf ../p$n; cp -r "$base" ../p$n; done
wcsphSolver > log.wcsphSolver 2>&1 || fail "serial run failed"
steps=$(grep -o "End of run: [0-9]* steps" log.wcsphSolver | grep -o "[0-9]*")
[ "$steps" -ge 200 ] || fail "only $steps steps"
for n in 1 2 3 4; do
  cd ../p$n
  setKey system/decomposeParDict numberOfSubdomains $n
  decomposeCase > log.decomposeCase
  timeout 300 mpirun --oversubscribe -np $n wcsphSolver -parallel > log.wcsphSolver 2>&1 ||
    fail "$n processes: $(tail -5 log.wcsphSolver)"
  reconstructCase > log.reconstructCase
  echo "== $n processes, $steps steps"
  $PY "$checks/compareParticles.py" --tol 1e-6 "$base/0.06/particles.h5" 0.06/particles.h5 ||
    fail "$n processes differ from the serial run"
  $PY "$checks/compareDat.py" "$base" . 1e-6 || fail "$n processes: gauge series differ"
done
echo "periodicStandingWave2D: OK"
