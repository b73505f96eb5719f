#!/bin/bash
# The 3D wave basin (issues 6 and 7), tutorials/waveBasin3D at a coarser dx 0.1 m: push plates
# (4 at this dx) with active absorption, periodic sides, sponge. On 2 processes (slabs along x:
# the plates on the first, whose gauges sum the fluid of both; the periodic sides imaged
# within each) the run matches the serial one particle by particle (double precision, 1e-6),
# with the same plate displacements and the same gauge, probe and reflection files. Again on 3
# processes in slabs along y, whose cuts (y = 0.67 and 1.33 m) run through plates 1 and 2: each
# of those plates has particles on two processes, moved alike, and its gauge sums both.
. "$(dirname "$0")/common.sh.inc"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
samePlates() {  # samePlates SERIAL PARALLEL: the plates' displacements in two waveMakers files agree
  $PY - "$1" "$2" <<'P'
import re, sys
a, b = ([float(v) for v in re.search(r"displacement \(([^)]*)\)", open(f).read()).group(1).split()] for f in sys.argv[1:3])
d = max(abs(x - y) for x, y in zip(a, b)) / max(abs(x) for x in a)
print("%d plates, displacement %.6g m, difference %.1e relative" % (len(a), a[0], d))
sys.exit(0 if len(a) == len(b) and len(a) >= 4 and d < 1e-9 else 1)
P
}
freshCase waveBasin3D waveBasin3D
setKey system/setupDict dx 0.1
setKey system/controlDict endTime 0.3
setKey system/controlDict writeInterval 0.15
echo "precision double;" >> constant/sphProperties
setupCase > log.setupCase
grep -q "paddle_3 " log.setupCase || fail "no plates paddle_0 ... in 3D: $(grep paddle log.setupCase)"
rm -rf ../par ../par3 && cp -r . ../par && cp -r . ../par3
wcsphSolver > log.wcsphSolver 2>&1 || fail "serial run failed: $(tail -5 log.wcsphSolver)"
cd ../par
decomposeCase > log.decomposeCase
timeout 300 mpirun --oversubscribe -np 2 wcsphSolver -parallel > log.wcsphSolver 2>&1 || fail "parallel run: $(tail -5 log.wcsphSolver)"
reconstructCase > log.reconstructCase
$PY "$checks/compareParticles.py" --tol 1e-6 ../case/0.3/particles.h5 0.3/particles.h5 || fail "2 processes differ"
$PY "$checks/compareDat.py" ../case . 1e-6 || fail "function-object files differ"
samePlates ../case/0.3/uniform/waveMakers processor0/0.3/uniform/waveMakers || fail "the plates moved otherwise on 2 processes"
cd ../par3
sed -i 's/^numberOfSubdomains .*/numberOfSubdomains 3;/; s/^method .*/method slab; direction y;/' system/decomposeParDict
decomposeCase > log.decomposeCase
$PY - processor*/0/particles.h5 <<'P' || fail "the y cuts do not run through two plates"
import sys, h5py, numpy as np
groups = [set(np.unique(h5py.File(f)["group"][:][h5py.File(f)["type"][:] == 2])) for f in sys.argv[1:]]
shared = [g for g in set.union(*groups) if sum(g in s for s in groups) > 1]
print("plates on more than one process:", sorted(int(g) for g in shared))
sys.exit(0 if len(shared) >= 2 else 1)
P
timeout 300 mpirun --oversubscribe -np 3 wcsphSolver -parallel > log.wcsphSolver 2>&1 || fail "3 processes: $(tail -5 log.wcsphSolver)"
reconstructCase > log.reconstructCase
$PY "$checks/compareParticles.py" --tol 1e-6 ../case/0.3/particles.h5 0.3/particles.h5 || fail "3 processes (y slabs) differ"
$PY "$checks/compareDat.py" ../case . 1e-6 || fail "function-object files differ on 3 processes"
for k in 0 1 2; do
  samePlates ../case/0.3/uniform/waveMakers processor$k/0.3/uniform/waveMakers || fail "process $k moved the plates otherwise"
done
echo "waveBasin3D: OK"
