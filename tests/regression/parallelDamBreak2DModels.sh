#!/bin/bash
# Issue 6 under MPI: damBreak2D at dx = 0.02 with the paper's scheme (laminar viscosity, CSPM
# Eq. 3-4, SPS Eq. 8-9; double precision) decomposed into 2 and 3 slabs matches the serial run
# particle by particle after 200+ steps (tolerance 1e-6 relative, as parallelDamBreak2D), nuT
# included: the SPS stresses that neighbours read reach the ghosts from their owners.
# correction=symmetricCSPM (parallelDamBreak2DSymmetricCspm.sh): that correction, with Fourtakas
# diffusion (as it is built), whose pairs read the neighbours' L^{-1} from their owners too.
. "$(dirname "$0")/common.sh.inc"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
corr=${correction:-CSPM}
name=parallelDamBreak2DModels
[ "$corr" = CSPM ] || name=$name-$corr
freshCase $name damBreak2D
setKey system/setupDict dx 0.02
setKey system/controlDict endTime 0.04
setKey system/controlDict writeInterval 0.02
sed -i "s/type        artificial;/type        laminar;/" constant/sphProperties
[ "$corr" = CSPM ] || sed -i "/^densityDiffusion/,/^}/s/^ *type .*/    type        Fourtakas;/" constant/sphProperties
printf 'precision double;\nkernelCorrection %s;\nturbulence SPS;\n' "$corr" >> constant/sphProperties
setupCase > log.setupCase
base=$PWD
for n in 2 3; do rm -rf ../p$n; cp -r "$base" ../p$n; done
wcsphSolver > log.wcsphSolver 2>&1 || fail "serial run failed: $(tail -3 log.wcsphSolver)"
steps=$(grep -o "End of run: [0-9]* steps" log.wcsphSolver | grep -o "[0-9]*")
[ "$steps" -ge 200 ] || fail "only $steps steps: the comparison needs 200"
for n in 2 3; do
  cd ../p$n
  slabRun $n "$steps" "$base" 0.04
  $PY - "$base/0.04/particles.h5" 0.04/particles.h5 <<'P' || fail "$n processes: nuT differs"
import sys
import h5py, numpy as np
with h5py.File(sys.argv[1]) as a, h5py.File(sys.argv[2]) as b:
    ia, ib = np.argsort(a["id"][:]), np.argsort(b["id"][:])
    na, nb = a["nuT"][:][ia], b["nuT"][:][ib]
    d = np.abs(na - nb).max() / na.max()
    print(f"nuT       max difference {d:.3e} relative (scale {na.max():.4g} m2/s)")
    sys.exit(0 if d <= 1e-6 and na.max() > 0 else 1)
P
done
echo "$name: OK"
