#!/usr/bin/python3
"""SPHERIC Test 2 (dam break on a box, issues 3 and 8): the four water heights H1-H4
(postProcessing/waterLevel/*/surfaceElevation.dat, gauges at x = 0.496, 0.992, 1.488, 2.638 m)
and the eight pressures P1-P8 (postProcessing/obstaclePressure/*/p.dat: P1-P4 up the box's
water-facing face, P5-P8 along its top) against MARIN's experiment (Kleefsman et al. 2005).

The data file's H1 and H3 columns are swapped (../shared/reference/data/spheric_test2/README.txt:
file H1 is x = 1.488 m, file H3 is x = 0.496 m); the comparison takes each gauge at its position.
Heights: the RMS difference over 0..--end, also over the experiment's range in that window; the
mean heights; the arrival (h > 0.02 m). Pressures: the arrival (p first above a fifth of the
experiment's largest pressure at that sensor, so the same level in Pa for both), the time of the
first impact's peak on the face (P1-P4: the largest pressure before 1 s; its size is an acoustic
spike of the weakly compressible model, so only the time is compared), and the mean pressure
over 0.5 s..--end (the wetted load after the impact) against the experiment's; a sensor the
experiment's water has not reached by --end (below 500 Pa) gets neither. Fails only if the
run did not reach --end (a blow-up).

usage: spheric.py CASE [--end 2] [--plot heights.png] [--pressure-plot pressure.png] [--json FILE]"""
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
ap.add_argument("--plot", default=None, help="the four water heights against the experiment (PNG)")
ap.add_argument("--pressure-plot", default=None, help="the eight pressures against the experiment (PNG)")
ap.add_argument("--data", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data",
                                               "spheric_test2", "test_case_2_exp_data.dat"))
a = ap.parse_args()

f = latest(a.case, "waterLevel", "surfaceElevation.dat")  # joined over restarts
if not f:
    sys.exit("spheric: no postProcessing/waterLevel/*/surfaceElevation.dat")
sim = np.loadtxt(f, comments="#")
exp = np.loadtxt(a.data, skiprows=1)
# Experiment columns: 0 time, 1-8 P1..P8, 9-12 file H1..H4 (file H1 <-> x=1.488, H3 <-> x=0.496).
# The run's gauges are in the tutorial's order, x = 0.496, 0.992, 1.488, 2.638 (columns 1-4).
gauges = [("H1", 0.496, 11, 1), ("H2", 0.992, 10, 2), ("H3", 1.488, 9, 3), ("H4", 2.638, 12, 4)]
tEnd = sim[-1, 0]
tMax = min(tEnd, a.end)
print(f"SPHERIC Test 2, {a.case}: simulated to t = {tEnd:.3f} s")
window = exp[:, 0] <= tMax
figures = {}
arr = lambda t, h, level: t[np.argmax(h > level)] if np.any(h > level) else float("nan")
for name, x, ce, cs in gauges:
    e = exp[window, ce]
    s = np.interp(exp[window, 0], sim[:, 0], sim[:, cs])
    rms = np.sqrt(np.mean((s - e) ** 2))
    nrms, meanError = rms / np.ptp(e), s.mean() / e.mean() - 1  # RMS over the experiment's range in the window
    figures.update({name + "Rms": float(rms), name + "Nrms": float(nrms), name + "MeanError": float(meanError)})
    ta, te = arr(sim[:, 0], sim[:, cs], 0.02), arr(exp[window, 0], e, 0.02)
    wet = "" if name == "H4" else f"; water arrives (h > 0.02 m) at {ta:.3f} s, experiment {te:.3f} s"
    print(f"  {name} (x = {x} m): RMS difference {rms:.4f} m over 0..{tMax:g} s ({100 * nrms:.1f} % of the"
          f" experiment's range); mean height sim {s.mean():.4f} m, experiment {e.mean():.4f} m"
          f" ({100 * meanError:+.1f} %); max sim {s.max():.3f}, experiment {e.max():.3f} m{wet}")

pfile = latest(a.case, "obstaclePressure", "p.dat")
P = np.loadtxt(pfile, comments="#", ndmin=2) if pfile else None
if P is not None and (P.shape[0] < 2 or P.shape[1] < 9 or P[0, 0] > 1.0):
    P = None  # a restart's record only, or not the eight sensors
if P is not None:
    Pw, Ew = P[P[:, 0] <= tMax], exp[window]
    first = lambda t, p: t[np.argmax(np.where(t <= 1.0, p, -np.inf))]  # the largest pressure before 1 s
    for k in range(8):
        name, ps, pe = f"P{k + 1}", Pw[:, k + 1], Ew[:, k + 1]
        level, wetted = 0.2 * pe.max(), pe.max() > 500  # wetted in the window (the noise is about +-50 Pa)
        if wetted:
            ta, te = arr(Pw[:, 0], ps, level), arr(Ew[:, 0], pe, level)
            figures[name + "ArrivalError"] = float(ta - te)
            line = f"  {name}: arrival (p > {level:.0f} Pa) sim {ta:.3f} s, experiment {te:.3f} s ({1000 * (ta - te):+.0f} ms)"
        else:
            line = f"  {name}: dry in the experiment up to {tMax:g} s"
        if k < 4:  # the face's sensors: the first impact
            tSim, tExp = first(Pw[:, 0], ps), first(Ew[:, 0], pe)
            figures[name.lower() + "PeakTime"] = float(tSim)
            figures[name.lower() + "PeakTimeError"] = float(tSim / tExp - 1)
            line += (f"; first peak sim t = {tSim:.3f} s ({ps[Pw[:, 0] <= 1.0].max():.0f} Pa), experiment"
                     f" t = {tExp:.3f} s ({pe[Ew[:, 0] <= 1.0].max():.0f} Pa): {100 * (tSim / tExp - 1):+.1f} %")
        ms, me = Pw[:, 0] >= 0.5, Ew[:, 0] >= 0.5
        if ms.any() and me.any() and wetted:
            figures[name + "MeanError"] = float(ps[ms].mean() / pe[me].mean() - 1)
            line += (f"; mean 0.5..{tMax:g} s sim {ps[ms].mean():.0f} Pa, experiment {pe[me].mean():.0f} Pa"
                     f" ({100 * (ps[ms].mean() / pe[me].mean() - 1):+.1f} %)")
        print(line)

if a.plot or a.pressure_plot:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
if a.plot:
    fig, axs = plt.subplots(4, 1, figsize=(7, 9), sharex=True)
    for ax, (name, x, ce, cs) in zip(axs, gauges):
        ax.plot(exp[:, 0], exp[:, ce], "k-", lw=0.8, label="experiment (MARIN)")
        ax.plot(sim[:, 0], sim[:, cs], "r-", label="sphbasin")
        ax.set_ylabel(f"{name} (x = {x} m) [m]")
        ax.legend()
        ax.grid(alpha=0.3)
    axs[-1].set_xlabel("t [s]")
    axs[-1].set_xlim(0, a.end)
    fig.tight_layout()
    fig.savefig(a.plot, dpi=120)
    print(f"  plot: {a.plot}")
if a.pressure_plot and P is not None:
    fig, axs = plt.subplots(4, 2, figsize=(11, 9), sharex=True)
    for k in range(8):
        ax = axs[k % 4, k // 4]
        ax.plot(exp[:, 0], exp[:, k + 1] / 1000, "k-", lw=0.6, label="experiment (MARIN)")
        ax.plot(P[:, 0], P[:, k + 1] / 1000, "r-", lw=0.6, label="sphbasin")
        ax.set_ylabel(f"P{k + 1} [kPa]")
        ax.set_ylim(-1, 1.5 * exp[exp[:, 0] <= a.end, k + 1].max() / 1000)  # the acoustic spike clipped
        ax.grid(alpha=0.3)
    axs[0, 0].legend()
    axs[0, 0].set_title("the box's face (P1 lowest)")
    axs[0, 1].set_title("the box's top (P5 nearest the face)")
    for ax in axs[-1]:
        ax.set_xlabel("t [s]")
        ax.set_xlim(0, a.end)
    fig.tight_layout()
    fig.savefig(a.pressure_plot, dpi=120)
    print(f"  plot: {a.pressure_plot}")
ok = tEnd >= a.end - 1e-6
print("  reached the end time" if ok else f"  FAILED: stopped at {tEnd} s before {a.end} s")
metrics.save(a.json, tEnd=float(tEnd), ok=bool(ok), **figures)
sys.exit(0 if ok else 1)
