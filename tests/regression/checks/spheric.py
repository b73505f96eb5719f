#!/usr/bin/python3
"""SPHERIC Test 2 (dam break on a box, issue 3): water heights H2 (x = 0.992 m) and H4
(x = 2.638 m) from postProcessing/waterLevel/*/surfaceElevation.dat against the experiment.
Prints the RMS difference (also over the experiment's range in the window), the arrival time at H2, the mean heights and the time of P1's first
peak (postProcessing/obstaclePressure); fails only if the run did not reach --end (a blow-up).

usage: spheric.py CASE [--end 2] [--plot out.png]"""
import argparse
import os
import sys

import numpy as np

import metrics
from records import latest

ap = argparse.ArgumentParser()
ap.add_argument("case")
ap.add_argument("--json", default=None, help="write the figures to this JSON file (bin/validate)")
ap.add_argument("--end", type=float, default=2.0)
ap.add_argument("--plot", default=None)
ap.add_argument("--data", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data",
                                               "spheric_test2", "test_case_2_exp_data.dat"))
a = ap.parse_args()

f = latest(a.case, "waterLevel", "surfaceElevation.dat")  # joined over restarts
if not f:
    sys.exit("spheric: no postProcessing/waterLevel/*/surfaceElevation.dat")
sim = np.loadtxt(f, comments="#")
exp = np.loadtxt(a.data, skiprows=1)
# Experiment columns: 0 time, 1-8 P1..P8, 9-12 file H1..H4 (file H1 <-> x=1.488, H3 <-> x=0.496).
expH = {"H2 (x = 0.992 m)": exp[:, 10], "H4 (x = 2.638 m)": exp[:, 12]}
simH = {"H2 (x = 0.992 m)": sim[:, 2], "H4 (x = 2.638 m)": sim[:, 4]}
tEnd = sim[-1, 0]
print(f"SPHERIC Test 2, {a.case}: simulated to t = {tEnd:.3f} s")
window = (exp[:, 0] <= min(tEnd, a.end))
figures = {}
for name in expH:
    e = expH[name][window]
    s = np.interp(exp[window, 0], sim[:, 0], simH[name])
    rms = np.sqrt(np.mean((s - e) ** 2))
    figures[name.split()[0] + "Rms"] = float(rms)
    figures[name.split()[0] + "MeanError"] = float(s.mean() / e.mean() - 1)
    # normalised RMS difference: over the experiment's range in the window (its max, from a dry bed)
    figures[name.split()[0] + "Nrms"] = float(rms / np.ptp(e))
    print(f"  {name}: RMS difference {rms:.4f} m over 0..{min(tEnd, a.end):g} s ({100 * rms / np.ptp(e):.1f} % of the"
          f" experiment's range); mean height sim {s.mean():.4f} m,"
          f" experiment {e.mean():.4f} m; max sim {s.max():.3f}, experiment {e.max():.3f} m")
arr = lambda t, h: t[np.argmax(h > 0.02)] if np.any(h > 0.02) else float("nan")
print(f"  arrival at H2 (h > 0.02 m): sim {arr(sim[:, 0], sim[:, 2]):.3f} s, experiment {arr(exp[:, 0], exp[:, 10]):.3f} s")
# P1 (on the box's face, 0.021 m up): the time of the first impact's peak, the largest pressure
# before t = 1 s (issue 8: within 5 % of the experiment's).
pfile = latest(a.case, "obstaclePressure", "p.dat")
if pfile:
    P = np.loadtxt(pfile, comments="#", ndmin=2)
if pfile and P.ndim == 2 and P.shape[0] > 1 and P.shape[1] > 1 and P[0, 0] <= 1.0:
    first = lambda t, p: t[np.argmax(np.where(t <= 1.0, p, -np.inf))]
    tSim, tExp = first(P[:, 0], P[:, 1]), first(exp[:, 0], exp[:, 1])
    figures["p1PeakTime"] = float(tSim)
    figures["p1PeakTimeError"] = float(tSim / tExp - 1)
    print(f"  P1 first peak: sim t = {tSim:.3f} s ({P[:, 1][P[:, 0] <= 1.0].max():.0f} Pa), experiment"
          f" t = {tExp:.3f} s ({exp[:, 1][exp[:, 0] <= 1.0].max():.0f} Pa): {100 * (tSim / tExp - 1):+.1f} %")
if a.plot:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for ax, name in zip(axs, expH):
        ax.plot(exp[:, 0], expH[name], "k-", lw=0.8, label="experiment (MARIN)")
        ax.plot(sim[:, 0], simH[name], "r-", label="sphbasin")
        ax.set_ylabel(f"{name} height [m]")
        ax.legend()
        ax.grid(alpha=0.3)
    axs[-1].set_xlabel("t [s]")
    axs[-1].set_xlim(0, a.end)
    fig.tight_layout()
    fig.savefig(a.plot, dpi=120)
    print(f"  plot: {a.plot}")
ok = tEnd >= a.end - 1e-6
print("  reached the end time" if ok else f"  FAILED: stopped at {tEnd} s before {a.end} s")
metrics.save(a.json, tEnd=float(tEnd), ok=bool(ok), **figures)
sys.exit(0 if ok else 1)
