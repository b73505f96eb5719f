#!/usr/bin/env python3
"""A body held in still water: the mean vertical force of its forces object (NAME/0/force.dat)
from t = 1 s on against its buoyancy rho0 g V (2D: V per metre). Exits 1 when off by more than
--tol (a fraction)."""
import argparse
import sys

import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("name")
    ap.add_argument("--volume", type=float, required=True, help="V [m^3], in 2D the area [m^2]")
    ap.add_argument("--tol", type=float, required=True)
    ap.add_argument("--rho0", type=float, default=1000.0)
    a = ap.parse_args()
    f = np.loadtxt("postProcessing/%s/0/force.dat" % a.name, comments="#")
    B = a.rho0 * 9.81 * a.volume
    last = f[f[:, 0] >= 1.0]
    fz = last[:, 3].mean()
    print(f"{a.name}: mean Fz over t = 1-{last[-1, 0]:g} s = {fz:.2f} N/m, buoyancy {B:.2f} N/m "
          f"({100 * (fz / B - 1):+.2f} %); Fx {last[:, 1].mean():.3f} N/m")
    return 0 if abs(fz / B - 1) <= a.tol else 1


if __name__ == "__main__":
    sys.exit(main())
