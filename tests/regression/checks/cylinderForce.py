#!/usr/bin/env python3
"""Waves on a vertical cylinder (tutorials/verticalCylinder3D, paper §6) against MacCamy & Fuchs
(formulas.md (c), as bin/plotPostProcessing computes it): the in-line force F_x and the
overturning moment about the bed (M_y about the CofR on the bed) over a steady window, each
amplitude half the mean range per wave period, and the first harmonic's amplitude (a least-squares
fit of mean, first and second harmonic per period, averaged over the periods), as ratios to the
linear theory's. Particle noise lifts the half range but not the first harmonic, the part linear
theory predicts (session 24: 5 N of a 67 N first harmonic in one run). Exits 1 when either is off
by more than --tol (case A); for the steeper case B the excess over linear theory is the figure
(the paper: 12 % force, 15 % moment)."""
import argparse
import importlib.machinery
import importlib.util
import os
import sys

import numpy as np

import metrics
from records import latest

here = os.path.dirname(os.path.abspath(__file__))
_loader = importlib.machinery.SourceFileLoader("plotPostProcessing", os.path.join(here, "..", "..", "..", "bin",
                                                                                   "plotPostProcessing"))
_spec = importlib.util.spec_from_loader("plotPostProcessing", _loader)
ppp = importlib.util.module_from_spec(_spec)
_loader.exec_module(ppp)


def amplitude(t, v, T):
    """Half the mean range over whole periods of the record."""
    n = int((t[-1] - t[0]) / T)
    r = [np.ptp(v[(t >= t[0] + k * T) & (t < t[0] + (k + 1) * T)]) for k in range(n)]
    return 0.5 * float(np.mean(r)) if r else float("nan")


def first_harmonic(ts, v, w):
    """Complex amplitude c of v ~ Re(c exp(i w t)), fitted with the mean and the second harmonic
    (least squares; blind to noise well above w). Shared by linearBasin.py and incidentKinematics.py."""
    A = np.c_[np.ones_like(ts), np.cos(w * ts), np.sin(w * ts), np.cos(2 * w * ts), np.sin(2 * w * ts)]
    c = np.linalg.lstsq(A, v, rcond=None)[0]
    return complex(c[1], -c[2])


def harmonic(t, v, T):
    """The first harmonic's amplitude over each whole period of the record, averaged over the periods."""
    n, w = int((t[-1] - t[0]) / T), 2 * np.pi / T
    amps = [abs(first_harmonic(t[s], v[s], w))
            for s in ((t >= t[0] + k * T) & (t < t[0] + (k + 1) * T) for k in range(n))]
    return float(np.mean(amps)) if amps else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--H", type=float, required=True)
    ap.add_argument("--T", type=float, default=1.2)
    ap.add_argument("--d", type=float, default=0.5)
    ap.add_argument("--a", type=float, default=0.23)
    ap.add_argument("--name", default="cylinder")
    ap.add_argument("--window", type=float, nargs=2, required=True)
    ap.add_argument("--tol", type=float, default=None, help="allowed |amplitude / MacCamy-Fuchs - 1|")
    ap.add_argument("--factor", type=float, default=1.0,
                    help="scales force and moment: 2 for the half-cylinder of a basin halved on its symmetry plane")
    ap.add_argument("--incident", type=float, nargs=2, default=(7.0, 9.4),
                    help="window [s] of the first gauge (x = 4 m): the wave at full height there (from 7 s; group "
                         "speed 1.1 m/s), before the bulk of the cylinder's scattered waves returns (about 10 s)")
    ap.add_argument("--json", default=None)
    ap.add_argument("--prefix", default="",
                    help="prefixes the JSON keys (forceError -> PREFIXForceError), so that a second loads object "
                         "(e.g. --name cylinderPressure, the pressure integrated over the face) adds its own figures")
    a = ap.parse_args()
    F0, M0, _ = ppp.maccamy_fuchs(a.H, a.T, a.d, a.a)
    f = np.loadtxt(latest(a.case, a.name, "force.dat"), comments="#")
    m = np.loadtxt(latest(a.case, a.name, "moment.dat"), comments="#")
    sel = (f[:, 0] >= a.window[0]) & (f[:, 0] <= a.window[1])
    Fa = a.factor * amplitude(f[sel, 0], f[sel, 1], a.T)
    Ma = a.factor * amplitude(m[sel, 0], m[sel, 2], a.T)
    ef, em = Fa / F0 - 1, Ma / M0 - 1
    F1 = a.factor * harmonic(f[sel, 0], f[sel, 1], a.T)
    M1 = a.factor * harmonic(m[sel, 0], m[sel, 2], a.T)
    ef1, em1 = F1 / F0 - 1, M1 / M0 - 1
    print("%s: " % a.name + "cylinder a = %g m, H = %g m, T = %g s, d = %g m, window %g-%g s" % (a.a, a.H, a.T, a.d, *a.window) +
          (", loads x %g (symmetry)" % a.factor if a.factor != 1 else ""))
    print("  force amplitude  %.3f N   MacCamy & Fuchs %.3f N    %+.1f %%" % (Fa, F0, 100 * ef))
    print("  moment amplitude %.3f N m MacCamy & Fuchs %.3f N m  %+.1f %%" % (Ma, M0, 100 * em))
    print("  first harmonic: force %.3f N (%+.1f %%), moment %.3f N m (%+.1f %%)" % (F1, 100 * ef1, M1, 100 * em1))
    extra = {}
    g = latest(a.case, "surfaceElevation", "surfaceElevation.dat")
    if g is not None:  # linear theory scales with H: the loads against the height that arrives
        e = np.loadtxt(g, comments="#")
        w = (e[:, 0] >= a.incident[0]) & (e[:, 0] <= a.incident[1])
        Hin = 2 * amplitude(e[w, 0], e[w, 1], a.T)
        extra = dict(incidentHeightRatio=Hin / a.H, forceErrorIncident=Fa / (F0 * Hin / a.H) - 1,
                     momentErrorIncident=Ma / (M0 * Hin / a.H) - 1)
        print("  incident height at the first gauge, %g-%g s: %.4f m = %.3f H; against MacCamy & Fuchs for it:"
              " force %+.1f %%, moment %+.1f %%" % (*a.incident, Hin, Hin / a.H, 100 * extra["forceErrorIncident"],
                                                   100 * extra["momentErrorIncident"]))
    ok = a.tol is None or max(abs(ef), abs(em), abs(ef1), abs(em1)) <= a.tol
    figures = dict(forceError=ef, momentError=em, forceError1st=ef1, momentError1st=em1, ok=bool(ok), **extra)
    if a.prefix:
        figures = {a.prefix + k[0].upper() + k[1:]: v for k, v in figures.items()}
    metrics.save(a.json, **figures)
    print("%s:" % a.name, "ok" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
