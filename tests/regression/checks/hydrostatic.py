#!/usr/bin/python3
"""Hydrostatic tank check (issue 3): at the last time (or the given ones) the pressure is
rho0 g (depth - z), the water is at rest, no particle has crossed a wall.

usage: hydrostatic.py CASE DEPTH [--time T] [--xmax X] [--ymax Y] [--tol-bottom 0.02]
       [--tol-rms 0.02] [--tol-speed 0.005]
Exit status 1 when a criterion fails."""
import argparse
import math
import sys

import numpy as np

import metrics
import particles

ap = argparse.ArgumentParser()
ap.add_argument("case")
ap.add_argument("--json", default=None, help="write the figures to this JSON file (bin/validate)")
ap.add_argument("depth", type=float)
ap.add_argument("--time", default=None)
ap.add_argument("--xmax", type=float, required=True)
ap.add_argument("--ymax", type=float, default=None)
ap.add_argument("--rho0", type=float, default=1000.0)
ap.add_argument("--g", type=float, default=9.81)
ap.add_argument("--tol-bottom", type=float, default=0.02)
ap.add_argument("--tol-rms", type=float, default=0.02)
ap.add_argument("--tol-speed", type=float, default=0.005)
a = ap.parse_args()

t = a.time or particles.times(a.case)[-1]
d = particles.read(a.case, t)
fl = d["type"] == 0
x, y, z = d["position"][fl].T
p = d["pressure"][fl]
u = np.linalg.norm(d["velocity"][fl], axis=1)
dx = float(d["attrs"]["dx"])
pref = a.rho0 * a.g * a.depth
# Bottom pressure: fluid in the lowest layer, brought down to the bed hydrostatically.
bottom = z < 1.5 * dx
pb = np.mean(p[bottom] + a.rho0 * a.g * z[bottom])
# The profile: against the exact hydrostatic pressure at each particle's height.
err = p - a.rho0 * a.g * (a.depth - z)
rms = math.sqrt(np.mean(err**2))
umax = u.max()
inside = (x >= 0) & (x <= a.xmax) & (z >= 0)
if a.ymax is not None:
    inside &= (y >= 0) & (y <= a.ymax)
checks = [
    ("bottom pressure / (rho0 g depth) - 1", abs(pb / pref - 1), a.tol_bottom),
    ("pressure RMS error / (rho0 g depth)", rms / pref, a.tol_rms),
    ("max speed / sqrt(g depth)", umax / math.sqrt(a.g * a.depth), a.tol_speed),
    ("fluid particles outside the tank", float((~inside).sum()), 0.0),
]
print(f"hydrostatic check of {a.case} at t = {t}: {fl.sum()} fluid particles, dx = {dx}")
ok = True
for name, value, tol in checks:
    good = value <= tol
    ok &= good
    print(f"  {name:40s} {value:10.4g}  (tolerance {tol:g})  {'ok' if good else 'FAILED'}")
metrics.save(a.json, time=float(t), bottomPressureError=checks[0][1], pressureRmsError=checks[1][1],
             maxSpeed=checks[2][1], outsideTank=int(checks[3][1]), ok=bool(ok))
sys.exit(0 if ok else 1)
