#!/bin/bash
# Issue 6 (CSPM, Eq. 3-4; SPS-LES, Eq. 8-9): the damBreak2D tutorial at dx = 0.02 (2 MPI
# processes, as its Allrun) with `kernelCorrection CSPM;`, with `turbulence SPS;`, and with
# both (laminar viscosity, the paper's scheme) runs to t = 0.3 s without blow-up: every fluid
# particle kept, densities within 2 % of rho0, the front between x/a = 1.3 and 2.6; the eddy
# viscosity nuT is written only when SPS is on (finite, >= 0, not all zero).
. "$(dirname "$0")/common.sh.inc"
runVariant() {  # runVariant NAME VISCOSITY CORRECTION TURBULENCE
  freshCase "damBreak2DModels/$1" damBreak2D
  setKey system/setupDict dx 0.02
  setKey system/controlDict endTime 0.3
  setKey system/controlDict writeInterval 0.1
  sed -i "s/type        artificial;/type        $2;/" constant/sphProperties
  printf 'kernelCorrection %s;\nturbulence { type %s; Cs 0.1; }\n' "$3" "$4" >> constant/sphProperties
  ./Allrun
  grep -q "ns per particle per step" log.wcsphSolver || fail "$1: no end-of-run report"
  $PY - "$1" "$4" <<'P'
import glob, os, sys
import h5py, numpy as np
name, turb = sys.argv[1], sys.argv[2]
times = sorted((d for d in os.listdir(".") if d.replace(".", "").isdigit()), key=float)
t0, t1 = times[0], times[-1]
assert abs(float(t1) - 0.3) < 1e-9, f"{name}: last time {t1}"
with h5py.File(f"{t0}/particles.h5") as a, h5py.File(f"{t1}/particles.h5") as b:
    n0 = int(np.sum(a["type"][:] == 0))
    fl = b["type"][:] == 0
    rho = b["density"][:][fl]
    x = b["position"][:][fl, 0]
    front = x.max()
    has = "nuT" in b
    print(f"{name}: t = {t1}, fluid {fl.sum()} of {n0}, density [{rho.min():.1f}, {rho.max():.1f}], "
          f"front x/a = {front:.3f}, nuT {'written' if has else 'absent'}", end="")
    ok = fl.sum() == n0 and rho.min() > 980 and rho.max() < 1020 and 1.3 < front < 2.6
    if turb == "SPS":
        nu = b["nuT"][:][fl]
        print(f", nuT max {nu.max():.3e} mean {nu.mean():.3e} m2/s", end="")
        ok = ok and np.all(np.isfinite(nu)) and nu.min() >= 0 and nu.max() > 0 and nu.max() < 1e-2
        ok = ok and "nuT" not in a  # set-up writes none
    else:
        ok = ok and not has
    print()
    sys.exit(0 if ok else 1)
P
  [ $? -eq 0 ] || fail "$1"
}
runVariant cspm artificial CSPM none
runVariant sps artificial none SPS
runVariant cspmSps laminar CSPM SPS
echo "damBreak2DModels: OK"
