#!/usr/bin/env python3
"""Compares the function-object files (.dat) of two cases: postProcessing/*/<time>/*.dat.

Each file must exist in both, with the same header lines and the same number of rows; values
may differ by tol (third argument) relative to the largest |value| of the file's value
columns (round-off of sums taken in another order; one scale per file, so that a velocity
component that is zero up to round-off is judged against the speed). Exits 1 on the first
difference beyond that.
"""
import glob
import os
import sys

import numpy as np


def read(path):
    head, rows = [], []
    for line in open(path):
        (head if line.startswith("#") else rows).append(line)
    return head, np.array([[float(v) for v in r.replace("(", " ").replace(")", " ").split()] for r in rows if r.strip()])


def main():
    a, b = sys.argv[1], sys.argv[2]
    tol = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-6
    files = sorted(glob.glob(os.path.join(a, "postProcessing", "*", "*", "*.dat")))
    if not files:
        print("no .dat files in", a)
        return 1
    for fa in files:
        rel = os.path.relpath(fa, a)
        fb = os.path.join(b, rel)
        if not os.path.exists(fb):
            print("missing:", fb)
            return 1
        ha, va = read(fa)
        hb, vb = read(fb)
        if ha != hb or va.shape != vb.shape:
            print("%s: headers or row counts differ (%s vs %s)" % (rel, va.shape, vb.shape))
            return 1
        if not va.size:
            d = 0.0
        else:
            scale = np.concatenate([np.abs(va[:, :1]).max(axis=0), [max(np.abs(va[:, 1:]).max(), 1e-30)] * (va.shape[1] - 1)])
            scale[0] = max(scale[0], 1e-30)
            d = (np.abs(va - vb) / scale).max()
        print("%-50s %4d rows: max difference %.2e relative" % (rel, len(va), d))
        if d > tol:
            print("FAIL: beyond", tol)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
