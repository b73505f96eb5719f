#!/usr/bin/env python3
"""How far a Shepard sum over the fluid's half support at the cylinder's face (as
surfacePressureForces takes it) moves linear diffraction's in-line pressure mode from its value
at the face: MacCamy & Fuchs's m = 1 mode, case A (a = 0.23 m, T = 1.2 s, d = 0.5 m), the
Wendland C2 kernel on a grid over the support, fluid where r > a and below the still level
(docs/validation.md, session 33).
  shepardAtFace.py [--dx 0.05] [--hcoef 1.5 2.5]
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "regression", "checks"))
from diffraction import radialMode1  # noqa: E402
from regularWaves import wavenumber  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dx", type=float, default=0.05)
    ap.add_argument("--hcoef", type=float, nargs="+", default=(1.5, 2.5))
    o = ap.parse_args()
    a, d = 0.23, 0.5
    k = wavenumber(1.2, d)

    def mode(r, th, z):
        return radialMode1(k, a, r) * np.cos(th) * np.cosh(k * z) / np.cosh(k * d)

    for c in o.hcoef:
        h = c * o.dx
        s = np.linspace(-2 * h, 2 * h, 41)
        X, Y, Z = np.meshgrid(s, s, s, indexing="ij")
        q = np.sqrt(X**2 + Y**2 + Z**2) / h
        W = np.where(q < 2, (1 - q / 2) ** 4 * (2 * q + 1), 0.0)
        for z0 in (0.1, 0.25, 0.4):
            px, py, pz = -a + X, Y, z0 + Z  # the face's front point, theta = pi, the axis at the origin
            r, th = np.hypot(px, py), np.arctan2(py, px)
            w = W * (r > a) * (pz < d)
            avg = (w * mode(r, th, pz)).sum() / w.sum()
            print("h = %.1f dx, %.2f m above the bed: Shepard sum / value at the face %.3f, the sum's centre %.3f m out"
                  % (c, z0, abs(avg) / abs(mode(a, np.pi, z0)), (w * (r - a)).sum() / w.sum()))


if __name__ == "__main__":
    main()
