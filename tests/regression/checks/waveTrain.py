#!/usr/bin/env python3
"""A wave train into a flume ended by a wall, and what is left of it (the paddle's active
absorption, Eq. 16): the paddle makes `stopTime` seconds of waves and stands still after; the
wall sends the train back; an absorbing paddle takes it out, a still one sends it back again.
Prints the RMS elevation of the incident train (gauges at x <= --xinc, over --incident) and
the RMS left over the gauges in the flume over --late, both after taking off each gauge's
still-water reading (t < 0.5 s); the residual is their ratio. Exits 1 when the residual is
above --max-residual or below --min-residual (the contrast run without absorption)."""
import argparse
import math
import sys

import metrics
from records import latest, surface_elevation


ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument("case")
ap.add_argument("--incident", type=float, nargs=2, default=(2.0, 5.0), help="window of the incident train [s]")
ap.add_argument("--xinc", type=float, default=2.0, help="gauges at x <= this see the incident train")
ap.add_argument("--late", type=float, nargs=2, default=(20.0, 25.0), help="window of what is left [s]")
ap.add_argument("--max-residual", type=float, default=None)
ap.add_argument("--min-residual", type=float, default=None)
ap.add_argument("--json", default=None, help="write the figures to this JSON file (bin/validate)")
a = ap.parse_args()
f = latest(a.case, "surfaceElevation", "surfaceElevation.dat")
if not f:
    sys.exit("no postProcessing/surfaceElevation/*/surfaceElevation.dat in %s" % a.case)
xs, t, eta = surface_elevation(f)
if t[-1] < a.late[1] - 0.05:
    sys.exit("the record ends at %.2f s, before the late window's end %.2f s" % (t[-1], a.late[1]))
eta = eta - eta[t < 0.5].mean(axis=0)
inc = [g for g, x in enumerate(xs) if x <= a.xinc]
wi = (t >= a.incident[0]) & (t < a.incident[1])
wl = (t >= a.late[0]) & (t < a.late[1])
rmsInc = math.sqrt((eta[wi][:, inc] ** 2).mean())
rmsLate = math.sqrt((eta[wl] ** 2).mean())
res = rmsLate / rmsInc
print("incident train: RMS %.5f m (x <= %g m, %g-%g s); left in the flume: RMS %.5f m (all gauges, %g-%g s); "
      "residual %.3f (energy %.1f %%)" % (rmsInc, a.xinc, a.incident[0], a.incident[1], rmsLate, a.late[0],
                                          a.late[1], res, 100 * res * res))
metrics.save(a.json, incidentRms=rmsInc, lateRms=rmsLate, residual=res)
ok = True
if a.max_residual is not None and res > a.max_residual:
    print("FAIL: residual %.3f > %.3f: the paddle does not absorb the returning train" % (res, a.max_residual))
    ok = False
if a.min_residual is not None and res < a.min_residual:
    print("FAIL: residual %.3f < %.3f: the contrast run (no absorption) should keep the train" % (res, a.min_residual))
    ok = False
print("wave train: " + ("OK" if ok else "FAIL"))
sys.exit(0 if ok else 1)
