#!/bin/bash
# MPI (issue 7): damBreak2D decomposed into 1-4 subdomains (slabs, and recursive bisection)
# matches the serial run particle by particle after 200+ steps (double precision; tolerance
# 1e-6 relative, measured ~1e-13); decomposeCase + reconstructCase is bitwise lossless; a
# parallel restart continues bitwise as the uninterrupted parallel run; a failure on one
# process stops all of them.
. "$(dirname "$0")/common.sh.inc"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
mpi() { local n=$1; shift; timeout 300 mpirun --oversubscribe -np "$n" "$@"; }
freshCase parallelDamBreak2D damBreak2D
setKey system/setupDict dx 0.02
setKey system/controlDict endTime 0.04
setKey system/controlDict writeInterval 0.02
grep -q "^precision" constant/sphProperties && setKey constant/sphProperties precision double ||
  echo "precision double;" >> constant/sphProperties
# Function objects: gauges (one dry), probes, the load on the left wall, the pressure
# integrated over a circle in the column (surfacePressureForces).
$PY - system/controlDict <<'P'
import sys
f = sys.argv[1]
s = open(f).read()
fo = """functions
{
    gauges { type surfaceElevation; gauges ((0.5 0) (1.1 0) (3 0)); }
    column { type probes; fields (p U); probeLocations ((0.5 0 0.5) (0.9 0 1.5)); }
    leftWall { type forces; patches (tank); region { min (-1 -1 -1); max (0.5 1 5); } CofR (0 0 0); }
    ring { type surfacePressureForces; surface { type cylinder; point1 (0.5 -1 0.4); point2 (0.5 1 0.4);
           radius 0.2; } CofR (0 0 0); }
}
"""
i = s.index("functions")
j, depth = s.index("{", i), 0
while True:  # the matching closing brace
    depth += {"{": 1, "}": -1}.get(s[j], 0)
    j += 1
    if depth == 0:
        break
open(f, "w").write(s[:i] + fo + s[j:])
P
cat > system/decomposeParDict <<'D'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          slab;
D
setupCase > log.setupCase
base=$PWD
for variant in 1:slab 2:slab 3:slab 4:slab 4:rcb; do
  n=${variant%%:*}; method=${variant#*:}
  rm -rf ../p$n$method; cp -r "$base" ../p$n$method
done
wcsphSolver > log.wcsphSolver 2>&1 || fail "serial run failed"
steps=$(grep -o "End of run: [0-9]* steps" log.wcsphSolver | grep -o "[0-9]*")
[ "$steps" -ge 200 ] || fail "only $steps steps: the comparison needs 200"
for variant in 1:slab 2:slab 3:slab 4:slab 4:rcb; do
  n=${variant%%:*}; method=${variant#*:}
  cd ../p$n$method
  setKey system/decomposeParDict numberOfSubdomains $n
  setKey system/decomposeParDict method $method
  decomposeCase > log.decomposeCase 2>&1 || fail "decomposeCase ($n, $method): $(tail -3 log.decomposeCase)"
  mkdir -p roundTrip && cp -r processor* system roundTrip/ && (cd roundTrip && reconstructCase -time 0 > log 2>&1) ||
    fail "reconstructCase of time 0 failed"
  $PY "$checks/compareParticles.py" --exact "$base/0/particles.h5" roundTrip/0/particles.h5 ||
    fail "decomposeCase + reconstructCase ($n, $method) is not lossless"
  mpi $n wcsphSolver -parallel > log.wcsphSolver 2>&1 || fail "$n processes ($method): $(tail -5 log.wcsphSolver)"
  grep -q "$steps steps" log.wcsphSolver || fail "$n processes took other steps than the serial $steps"
  reconstructCase > log.reconstructCase 2>&1 || fail "reconstructCase failed"
  echo "== $n processes, $method, $steps steps"
  $PY "$checks/compareParticles.py" --tol 1e-6 "$base/0.04/particles.h5" 0.04/particles.h5 ||
    fail "$n processes ($method) differ from the serial run"
  $PY "$checks/compareDat.py" "$base" . 1e-6 || fail "$n processes ($method): function-object output differs"
done
# Parallel restart: stop at 0.02, continue to 0.04; bitwise as the uninterrupted run.
cd "$base" && rm -rf ../restart && cp -r ../p2slab ../restart && cd ../restart
rm -rf processor* 0.0* && decomposeCase -time 0 > /dev/null
setKey system/controlDict endTime 0.02
mpi 2 wcsphSolver -parallel > log.first 2>&1 || fail "first part of the restart failed"
setKey system/controlDict endTime 0.04
mpi 2 wcsphSolver -parallel > log.second 2>&1 || fail "parallel restart failed"
grep -q "Restarting from time 0.02" log.second || fail "did not restart from 0.02: $(head -3 log.second)"
for r in 0 1; do
  $PY "$checks/compareParticles.py" --exact ../p2slab/processor$r/0.04/particles.h5 processor$r/0.04/particles.h5 ||
    fail "the parallel restart differs from the uninterrupted run (processor$r)"
done
# A failure on one process stops all (no hang): processor1's start file is damaged.
echo "not an HDF5 file" > processor1/0.04/particles.h5
set +e
mpi 2 wcsphSolver -parallel > log.failure 2>&1
rc=$?
set -e
[ $rc -ne 0 ] && [ $rc -ne 124 ] || fail "a failing process did not stop the run cleanly (exit $rc)"
grep -q "FATAL ERROR \[process 1 of 2\]" log.failure || fail "no message from the failing process: $(tail -5 log.failure)"
echo "parallelDamBreak2D: OK"
