#!/bin/bash
# Ghost-node walls (ghostNodeDBC, docs/boundaries.md) under MPI: damBreak2D at dx = 0.02 (double
# precision) on 1, 2 and 4 processes (slabs) matches the serial run particle by particle after
# 200+ steps (tolerance 1e-6 relative, as parallelDamBreak2D): each wall particle's mirror reads
# the fluid of its neighbours' halo, widened by the farthest mirror (GhostNode unit tests). The
# wall vectors come through decomposeCase, the run and reconstructCase unchanged.
. "$(dirname "$0")/common.sh.inc"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
freshCase parallelGhostNodeWalls2D damBreak2D
setKey system/setupDict dx 0.02
setKey system/controlDict endTime 0.04
setKey system/controlDict writeInterval 0.02
grep -q "^precision" constant/sphProperties && setKey constant/sphProperties precision double ||
  echo "precision double;" >> constant/sphProperties
sed -i 's/^\(    type  *\)modifiedDBC;/\1ghostNodeDBC;/; /^    beta  *[0-9.]*;/d' constant/sphProperties
grep -q ghostNodeDBC constant/sphProperties || fail "no modifiedDBC entry to replace in sphProperties"
setupCase > log.setupCase
base=$PWD
for n in 1 2 4; do rm -rf ../g$n; cp -r "$base" ../g$n; done
wcsphSolver > log.wcsphSolver 2>&1 || fail "serial run failed: $(tail -3 log.wcsphSolver)"
grep -q "ghostNodeDBC walls" log.wcsphSolver || fail "the run does not report ghostNodeDBC walls"
steps=$(grep -o "End of run: [0-9]* steps" log.wcsphSolver | grep -o "[0-9]*")
[ "$steps" -ge 200 ] || fail "only $steps steps: the comparison needs 200"
for n in 1 2 4; do
  cd ../g$n
  slabRun $n "$steps" "$base" 0.04
  $PY - "$base/0.04/particles.h5" 0.04/particles.h5 <<'P' || fail "$n processes: the wall vectors differ"
import sys
import h5py, numpy as np
with h5py.File(sys.argv[1]) as a, h5py.File(sys.argv[2]) as b:
    ia, ib = np.argsort(a["id"][:]), np.argsort(b["id"][:])
    same = all(np.array_equal(a[k][:][ia], b[k][:][ib]) for k in ("toWallX", "toWallY", "toWallZ"))
    walls = (a["type"][:] != 0).sum()
    print(f"toWall    {'equal' if same else 'DIFFER'} over {walls} boundary particles")
    sys.exit(0 if same and np.abs(a["toWallZ"][:]).max() > 0 else 1)
P
done
echo "parallelGhostNodeWalls2D: OK"
