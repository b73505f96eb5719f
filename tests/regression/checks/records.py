"""Reading the solver's postProcessing records (the checks' shared helpers)."""
import glob
import os

import numpy as np


def latest(case, name, file):
    """postProcessing/NAME/<startTime>/FILE of the latest start time (a restart's), or None."""
    runs = glob.glob(os.path.join(case, "postProcessing", name, "*", file))
    return max(runs, key=lambda p: float(p.split(os.sep)[-2])) if runs else None


def surface_elevation(path):
    """surfaceElevation.dat: the gauges' x, the times and eta (one column per gauge)."""
    xs = [float(l.split("(")[1].split()[0]) for l in open(path) if l.startswith("# Gauge")]
    d = np.loadtxt(path, comments="#", ndmin=2)
    return xs, d[:, 0], d[:, 1:]
