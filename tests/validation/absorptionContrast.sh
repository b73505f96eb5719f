#!/bin/bash
# The paddle's active absorption on and off (issue 6's contrast) where nothing else absorbs: a
# 6 s first-order wave train (H = 0.06 m, T = 1.2 s) into the regularWaves2D flume cut to 6 m
# and ended by the tank's wall, dx 0.02 m, 25 s (tests/regression/checks/waveTrainCase.py).
# The wall sends the train back; an absorbing paddle takes it out, a still one sends it back
# again. Prints, per run, the RMS elevation left over x = 0.5-5.5 m in 20-25 s against the
# incident train's (checks/waveTrain.py), and plots the elevations and the paddle's motion
# (waveTrain.png, paddle.png). Both runs at once, one thread each.
#   tests/validation/absorptionContrast.sh [DIR] [DX]   (default validation/absorptionContrast, 0.02)
set -u
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-$root/validation/absorptionContrast}
dx=${2:-0.02}
. "$root/etc/bashrc"
PY=${PY:-/usr/bin/python3}
checks=$root/tests/regression/checks
one() {
  local dir=$out/$1
  rm -rf "$dir"
  mkdir -p "$out"
  cp -r "$root/tutorials/regularWaves2D" "$dir"
  cd "$dir" || exit 1
  $PY "$checks/waveTrainCase.py" --absorption "$2" --dx "$dx" || exit 1
  setupCase > log.setupCase 2>&1 && OMP_NUM_THREADS=1 wcsphSolver > log.wcsphSolver 2>&1 || echo "$1: failed"
}
one absorptionOn yes &
one absorptionOff no &
wait
for c in absorptionOn absorptionOff; do
  echo -n "$c: "
  $PY "$checks/waveTrain.py" "$out/$c" --json "$out/$c/waveTrain.json" | grep "^incident"
done
$PY - "$out" "$checks" <<'P'
import sys
sys.path.insert(0, sys.argv[2])
import numpy as np
from records import latest, surface_elevation
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
out = sys.argv[1]
fig, axs = plt.subplots(3, 1, figsize=(10, 7), sharex=True)
for c in ("absorptionOn", "absorptionOff"):
    xs, t, eta = surface_elevation(latest("%s/%s" % (out, c), "surfaceElevation", "surfaceElevation.dat"))
    eta = eta - eta[t < 0.5].mean(axis=0)
    for ax, g in zip(axs, (1, 3, 5)):
        ax.plot(t, eta[:, g], lw=0.8, label=c)
        ax.set_ylabel("eta at x = %g m [m]" % xs[g])
axs[0].legend()
axs[0].set_title("6 s wave train, H = 0.06 m, T = 1.2 s, into a 6 m flume ended by a wall")
axs[-1].set_xlabel("t [s]")
fig.savefig(out + "/waveTrain.png", dpi=90)
fig, axs = plt.subplots(2, 1, figsize=(10, 5), sharex=True)
for c in ("absorptionOn", "absorptionOff"):
    p = np.loadtxt(latest("%s/%s" % (out, c), "paddle", "paddle.dat"), comments="#")
    axs[0].plot(p[:, 0], p[:, 1], lw=0.8, label=c)
    axs[1].plot(p[:, 0], p[:, 2], lw=0.8)
axs[0].set_ylabel("paddle X [m]")
axs[1].set_ylabel("paddle U [m/s]")
axs[1].set_xlabel("t [s]")
axs[0].legend()
fig.savefig(out + "/paddle.png", dpi=90)
print("plots: %s/waveTrain.png, %s/paddle.png" % (out, out))
P
