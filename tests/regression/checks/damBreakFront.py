#!/usr/bin/python3
"""Dam-break front check (issue 3): the surge front x/a against Martin & Moyce (1952),
n^2 = 2, a = 2.25 in (T = t sqrt(2 g / a), Z = x / a), over their points before the front
reaches the far wall; no fluid particle through a wall; the fluid particle count conserved
until then.

usage: damBreakFront.py CASE --a 1 --length 4 [--tol 0.05] [--plot out.png]
Exit status 1 when a criterion fails."""
import argparse
import math
import os
import sys

import numpy as np

import metrics
import particles

ap = argparse.ArgumentParser()
ap.add_argument("case")
ap.add_argument("--a", type=float, default=1.0, help="column width [m]")
ap.add_argument("--length", type=float, default=4.0, help="tank length (inner) [m]")
ap.add_argument("--height", type=float, default=3.0, help="tank height (inner) [m]")
ap.add_argument("--g", type=float, default=9.81)
ap.add_argument("--tol", type=float, default=0.05, help="mean relative error allowed")
ap.add_argument("--plot", default=None)
ap.add_argument("--json", default=None, help="write the figures to this JSON file (bin/validate)")
ap.add_argument("--data", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data",
                                               "dambreak2d", "martin_moyce_1952_a2.25in_n2_2.dat"))
a = ap.parse_args()

mm = np.loadtxt(a.data)
koFile = os.path.join(os.path.dirname(a.data), "koshizuka_oka_1996_dualsphysics.txt")
ko = np.loadtxt(koFile, skiprows=2) if os.path.exists(koFile) else None  # [s], [m]; 1 m x 2 m column
T, Z, counts, escaped, inLayers = [], [], [], 0, 0
for t in particles.times(a.case):
    d = particles.read(a.case, t)
    fl = d["type"] == 0
    x, z = d["position"][fl][:, 0], d["position"][fl][:, 2]
    T.append(float(t) * math.sqrt(2 * a.g / a.a))
    Z.append(x.max() / a.a)
    counts.append(int(fl.sum()))
    dx = float(d["attrs"]["dx"])
    # Through a wall: beyond the outer boundary layer (1.5 dx outside the inner face); a
    # particle between the face and that layer is counted apart (it entered the layers).
    escaped += int(((x < -1.5 * dx) | (x > a.length + 1.5 * dx) | (z < -1.5 * dx)).sum())
    inLayers += int(((x < 0) | (x > a.length) | (z < 0)).sum())
T, Z, counts = np.array(T), np.array(Z), np.array(counts)
beforeWall = Z < a.length / a.a
usable = [(tm, zm) for tm, zm in mm if tm <= T[beforeWall].max() and zm < a.length / a.a]
if not usable:
    print("damBreakFront: no Martin & Moyce point inside the simulated time")
    sys.exit(1)
errors = [np.interp(tm, T, Z) / zm - 1 for tm, zm in usable]
mean = float(np.mean(np.abs(errors)))
countOk = bool(np.all(counts[beforeWall] == counts[0]))
print(f"dam-break front of {a.case}: {len(T)} times, {counts[0]} fluid particles")
for (tm, zm), e in zip(usable, errors):
    print(f"  T = {tm:6.3f}  Z(experiment) = {zm:6.3f}  Z(sph) = {zm * (1 + e):6.3f}  {100 * e:+6.1f} %")
if ko is not None:  # for comparison only (no criterion)
    koT = ko[:, 0] * math.sqrt(2 * a.g / a.a)
    koErr = [np.interp(tk, T, Z) / (xk / a.a) - 1 for tk, xk in zip(koT, ko[:, 1])
             if tk <= T[beforeWall].max() and xk < a.length]
    if koErr:
        print(f"  (Koshizuka & Oka 1996, same column: mean relative error {100 * np.mean(np.abs(koErr)):.1f} % over"
              f" {len(koErr)} points, no criterion)")
ok = True
for name, good, text in [
    ("mean relative error", mean <= a.tol, f"{100 * mean:.1f} % (tolerance {100 * a.tol:g} %)"),
    ("fluid particles through a wall", escaped == 0, f"{escaped} ({inLayers} particle-times inside the layers)"),
    ("fluid count conserved before the far wall", countOk, str(sorted(set(counts[beforeWall].tolist()))))]:
    ok &= good
    print(f"  {name:44s} {text:30s} {'ok' if good else 'FAILED'}")
if a.plot:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(T, Z, "-", label="sphbasin")
    ax.plot(mm[:, 0], mm[:, 1], "o", label="Martin & Moyce (1952), a = 2.25 in")
    if ko is not None:
        ax.plot(ko[:, 0] * math.sqrt(2 * a.g / a.a), ko[:, 1] / a.a, "s", mfc="none", label="Koshizuka & Oka (1996)")
    ax.set_xlabel(r"$T = t\sqrt{2g/a}$")
    ax.set_ylabel(r"$Z = x/a$")
    ax.set_ylim(1, a.length / a.a)
    ax.set_xlim(0, T[beforeWall].max() * 1.05)
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(a.plot, dpi=120)
    print(f"  plot: {a.plot}")
metrics.save(a.json, frontError=mean, frontErrorKO=float(np.mean(np.abs(koErr))) if ko is not None and koErr else None,
             wallEscapes=escaped, fluidCountKept=countOk, ok=bool(ok))
sys.exit(0 if ok else 1)
